// Live view: a self-contained WebGL2 page (docs/live.md) running the raster module's own shader
// programs (GLSL ES 3.00 prelude) beside precomputed reference images and a GPU error heatmap.
// Builds the page's data here: environments as RGBE cube faces, the built-in normal maps, the
// reference grid (raytrace), the colour map. Depends on the scene, raster, raytrace and
// experiments (RGBE, base64) libraries.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "glassbench/scene/environment.h"
#include "glassbench/scene/scene.h"

namespace glassbench {

struct LiveOptions {
    int size = 256;                                       // page image width = height, pixels, [16, 1024]
    int face_size = 256;                                  // cube-map face size of every environment, texels, [8, 1024]
    std::vector<double> ior_grid{1.1, 1.33, 1.52, 1.8, 2.4};  // IORs with references (the scene's is added), (1, 4]
    // reference samples per pixel, a perfect square n*n on the n x n grid of sub-pixel centres;
    // 1 (pixel centres) is the page's own footprint, so the error map compares like with like
    int spp = 1;
    // A finite environment's other axes, each varied alone from the scene's point (IOR, distance,
    // offset 0): environment distances as multiples of the scene's environment.distance (the
    // scene's own, 1, is added), (0, 1000]; and offsets of object 0 along world +x, scene units,
    // [-1000, 1000] (0 is the scene's). Each point's scene must pass validate_scene. Unused for an
    // infinitely distant environment.
    std::vector<double> distance_grid{1.5, 2.0, 4.0};
    std::vector<double> offset_grid{-0.5, 0.5};
    std::string shader;                                   // GLSL file of user_shade() the editor starts from; "" = the scene's raster.shader, else the shipped example
    std::vector<std::string> environments;                // extra equirect images (EXR/HDR), named by file stem
    std::function<void(int done, int total)> progress;    // after each reference image; may be empty
    CubeProgress environment_progress;                    // during each environment's cube conversion; may be empty
};

// Throws InputError naming the option for values outside the documented ranges.
void validate_live_options(const LiveOptions& options);

// The scene the page starts from: the camera made size x size, the environment's face size set,
// raster MSAA 1 and mesh geometry (what the page draws).
Scene live_scene(const Scene& scene, const LiveOptions& options);

// An environment exactly as the page holds it: the cube map built at options.face_size, then every
// texel sent through the page's RGBE encoding and decoded back (the raster comparison must sample
// these texels, not the unquantised ones).
Environment live_environment(const Scene& scene, const LiveOptions& options);

// The scene with object 0 moved `offset` scene units along world +x (the page's offset slider): a
// sphere's centre, a mesh's transform.translate.
Scene live_offset_scene(const Scene& scene, double offset);

struct LivePageSummary {
    std::size_t bytes = 0;   // size of live.html
    int references = 0;      // reference images embedded
    int environments = 0;    // environments embedded
};

// Renders the references and writes dir/live.html atomically (OutputError if dir is not writable).
LivePageSummary write_live_page(const Scene& scene, const LiveOptions& options, const std::string& dir);

}  // namespace glassbench
