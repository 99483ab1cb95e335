// Regions of an image that statistics are reported for: the whole image, the object (the sphere),
// the background and a silhouette band, from a coverage channel or a user's mask image; on an
// image of several objects also one region per object, from the reference's object_id channel.
// Depends on the foundation's Image only.
#pragma once

#include <string>
#include <vector>

#include "glassbench/core/image.h"

namespace glassbench {

// Per-pixel labels; every pixel has exactly one, so object, background and silhouette partition
// the image. "image" is the union of all three.
enum class Region : unsigned char { object = 0, background = 1, silhouette = 2 };

// The region names every image with coverage has, in report order: "image", "object",
// "background", "silhouette".
const std::vector<std::string>& region_names();

// The name of object k's region, "object.<k>" (k its index in the scene's objects; 0 the subject).
std::string object_region_name(int id);
// The object index a name "object.<k>" stands for (k decimal, no sign or leading zero, < 10^6),
// else -1.
int object_region_id(const std::string& region);
// A name some image may have: one of region_names() or an object_region_name().
bool is_region_name(const std::string& region);
// Those names, for messages: "image, object, background, silhouette, object.<k>".
std::string region_name_list();

struct RegionOptions {
    float coverage_epsilon = 1e-3f;  // coverage >= 1 - eps is full, <= eps is empty (coverage in [0, 1])
    int silhouette_radius = 2;       // pixels: the band is the edge pixels dilated by this square radius
};

struct Regions {
    int width = 0;
    int height = 0;
    std::vector<Region> labels;  // width*height labels; empty when no coverage was available
    std::string source;          // where the coverage came from, e.g. "reference channel coverage"
    std::vector<int> object_ids; // width*height per-object labels (-1: in no object's region); empty without objects
    std::vector<int> objects;    // the ids with a region, ascending; empty unless more than one object appears

    bool available() const { return !labels.empty(); }
    // This image's region names in report order: "image"; with coverage "object", then
    // "object.<k>" for each of `objects`, "background", "silhouette".
    std::vector<std::string> names() const;
    // Why the image (`image`: its name in the message) has no region named `region`, to follow
    // the quoted name in a message: "is not a region name", "needs a coverage channel or --mask
    // (IMAGE has none)" or "is not a region of IMAGE (its regions: ...)".
    std::string absence(const std::string& region, const std::string& image = "this image") const;
    // 1 where the pixel belongs to the named region ("image": every pixel), else 0. Throws
    // InputError (with absence()) for a name this image has no region of.
    std::vector<unsigned char> mask(const std::string& region) const;
};

// Labels from coverage in [0, 1]. Edge pixels are the partially covered ones (eps < c < 1 - eps)
// and full or empty pixels with a 4-neighbour of the other kind (a hard mask edge). The
// silhouette band is every pixel within silhouette_radius (Chebyshev distance) of an edge pixel;
// outside it, full pixels are object and all others background.
Regions regions_from_coverage(const std::vector<float>& coverage, int width, int height,
                              const RegionOptions& options, std::string source);

// Adds the per-object regions when more than one object id appears in `object_id` (the
// reference's channel: per pixel the object most of its samples hit first, -1 for none).
// "object.<k>" is the object region's pixels whose id is k and that lie farther than
// options.silhouette_radius + 1 (Chebyshev) from every id edge (a pixel of an object with a
// 4-neighbour of another object): where one object stands before another, coverage is full across
// its rim, and this seam band keeps that rim out of its region as the silhouette band does against
// the background (one pixel wider, as an id edge pixel stands for the mixed pixel a partial pixel
// would be, and the coverage band's edges take the partial pixel and the full one beside it). Seam
// pixels stay in "object", in no per-object region; silhouette pixels are in none either (a
// partial pixel's id names the object most of its hitting samples hit, however many missed).
// Throws InputError naming `source` for an id that is not an integer >= -1.
void add_object_regions(Regions& regions, const std::vector<float>& object_id, const RegionOptions& options,
                        const std::string& source);

// The coverage a mask image stands for: its channel "coverage", else "A", else its first channel.
std::vector<float> mask_coverage(const Image& mask);

}  // namespace glassbench
