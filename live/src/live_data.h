// The live page's embedded data as JSON: shader programs, environments, normal maps, reference
// grid and colour map. Private to the live library. Depends on nlohmann-json and the scene library.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/scene/environment.h"
#include "glassbench/live/live.h"

namespace glassbench::live_detail {

struct NamedEnvironment {
    std::string name;
    Environment environment;
};

// The scene's own environment first, then options.environments (each a scene copy with that
// equirect), all quantised as live_environment(); names are unique (file stems, "scene" first).
std::vector<NamedEnvironment> page_environments(const Scene& scene, const LiveOptions& options);

// The page's programs: {"texts": [each distinct GLSL text once], "placeholder": the text standing
// for the user's shader, "background": {vertex, fragment}, "<method>": {"vertex": i, "objects": [i
// per object], "normal_map": i (object 0 with a built-in map, when it is a sphere)}} for every
// method the page can draw (page_methods), i indexing "texts"; raster_program_source_es300() with
// each object's switches, and for method shader with the placeholder as the user's text. Method
// two-sided adds "back_faces": {"vertex": i, "objects": [i per object]} (raster_back_face_source_es300),
// dynamic-cube "first_level": the method whose programs draw its cubes' first level.
nlohmann::json page_programs(const Scene& scene);

// [{"name", "available", "why"}] for every raster method but background, in raster_method_names() order:
// the page draws every method the raster can draw on the scene (method_cannot_draw says why not).
nlohmann::json page_methods(const Scene& scene);

// {"name", "size", "rgbe": base64 of the six faces' RGBE bytes, +X..-Z}.
nlohmann::json environment_json(const NamedEnvironment& env);

// [{"name", "width", "height", "xyz8": base64 of round(127.5 (m + 1)) per component}] of the built-ins.
nlohmann::json normal_maps_json();

// The indices the page's dispersion program adds to its IOR slider per channel: the scene's
// dispersion minus its ior, or BK7's at the scene's wavelengths minus BK7's green index.
glm::dvec3 dispersion_offsets(const Scene& scene);

// One reference image's settings: object 0's material and index, the environment's distance
// (infinity: the scene's infinite one) and object 0's offset along world +x.
struct ReferencePoint {
    std::string material;  // "mirror", "glass" or "dispersion"
    double ior;
    double distance;
    double offset;
};

// The grid, one axis at a time from the scene's point: a mirror there, glass and dispersive glass
// at each IOR of options.ior_grid; with a finite environment, a mirror and glass at each other
// distance of options.distance_grid (times the scene's) and each nonzero offset of
// options.offset_grid, at the scene's IOR.
std::vector<ReferencePoint> reference_points(const Scene& scene, const LiveOptions& options);

// The scene at a grid point (object 0's material, the environment's distance, object 0's offset),
// with the scene's reference.spectral wherever every object's glass can be traced spectrally
// (spectral_traceable): at the scene's own IOR its dispersive glass keeps its formula; elsewhere
// the page's indices (IOR plus offsets) are three indices, traced as R, G, B (spectral 0).
Scene point_scene(const Scene& scene, const ReferencePoint& point);

// The reference images for every environment at every point, [{"env", "material", "ior",
// "distance" (0 for an infinite environment), "offset", "spectral" (its wavelengths, 0 for RGB),
// "label" (reference_kind_label: the page's caption), "rgbe"}]; coverage receives, for each
// offset, the objects' pixel coverage (8-bit, base64), the same for every material and distance:
// [{"offset", "bytes"}].
nlohmann::json references_json(const Scene& scene, const LiveOptions& options, const std::vector<NamedEnvironment>& envs,
                               nlohmann::json& coverage);

// 256 RGB8 entries of OIIO's colour map (sRGB-encoded), base64.
std::string colormap_lut(const std::string& name);

}  // namespace glassbench::live_detail
