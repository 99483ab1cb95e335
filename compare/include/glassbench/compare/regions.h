// Regions of an image that statistics are reported for: the whole image, the object (the sphere),
// the background and a silhouette band, from a coverage channel or a user's mask image.
// Depends on the foundation's Image only.
#pragma once

#include <string>
#include <vector>

#include "glassbench/core/image.h"

namespace glassbench {

// Per-pixel labels; every pixel has exactly one, so object, background and silhouette partition
// the image. "image" is the union of all three.
enum class Region : unsigned char { object = 0, background = 1, silhouette = 2 };

// The region names in report order: "image", "object", "background", "silhouette".
const std::vector<std::string>& region_names();

struct RegionOptions {
    float coverage_epsilon = 1e-3f;  // coverage >= 1 - eps is full, <= eps is empty (coverage in [0, 1])
    int silhouette_radius = 2;       // pixels: the band is the edge pixels dilated by this square radius
};

struct Regions {
    int width = 0;
    int height = 0;
    std::vector<Region> labels;  // width*height labels; empty when no coverage was available
    std::string source;          // where the coverage came from, e.g. "reference channel coverage"

    bool available() const { return !labels.empty(); }
    // 1 where the pixel belongs to the named region ("image": every pixel), else 0.
    std::vector<unsigned char> mask(const std::string& region) const;
};

// Labels from coverage in [0, 1]. Edge pixels are the partially covered ones (eps < c < 1 - eps)
// and full or empty pixels with a 4-neighbour of the other kind (a hard mask edge). The
// silhouette band is every pixel within silhouette_radius (Chebyshev distance) of an edge pixel;
// outside it, full pixels are object and all others background.
Regions regions_from_coverage(const std::vector<float>& coverage, int width, int height,
                              const RegionOptions& options, std::string source);

// The coverage a mask image stands for: its channel "coverage", else "A", else its first channel.
std::vector<float> mask_coverage(const Image& mask);

}  // namespace glassbench
