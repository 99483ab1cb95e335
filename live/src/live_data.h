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

// {"background": {vertex, fragment}, "<method>": {"plain": {...}, "normal_map": {...}}} for every
// sphere method, from raster_program_source_es300().
nlohmann::json page_programs(const Scene& scene);

// {"name", "size", "rgbe": base64 of the six faces' RGBE bytes, +X..-Z}.
nlohmann::json environment_json(const NamedEnvironment& env);

// [{"name", "width", "height", "xyz8": base64 of round(127.5 (m + 1)) per component}] of the built-ins.
nlohmann::json normal_maps_json();

// The indices the page's dispersion program adds to its IOR slider per channel: the scene's
// dispersion minus its ior, or BK7's at the scene's wavelengths minus BK7's green index.
glm::dvec3 dispersion_offsets(const Scene& scene);

// The reference grid for every environment: mirror, glass and dispersive glass at each IOR,
// [{"env", "material", "ior", "rgbe"}]; coverage receives the sphere's pixel coverage (8-bit,
// base64), the same for every material.
nlohmann::json references_json(const Scene& scene, const LiveOptions& options, const std::vector<NamedEnvironment>& envs,
                               std::string& coverage);

// 256 RGB8 entries of OIIO's colour map (sRGB-encoded), base64.
std::string colormap_lut(const std::string& name);

}  // namespace glassbench::live_detail
