// Scenes where environment mapping fails (the seed's §1.2), each built from a base scene by
// changing one thing: the environment brought near, the object moved off the environment's centre,
// a chrome neighbour beside it, a non-convex shape in its place. `glassbench stability` and sweep
// specs' built-in axes ({"builtin": NAME, "values": [...]}) both build their points here.
// Depends on the scene library and nlohmann-json.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "glassbench/scene/scene.h"

namespace glassbench {

// A built-in failure axis: its name, the key its value has in a point's params, the value that
// gives the base scene as the axis sees it (the environment mapping's best case), and the cause a
// stability point names when its error grows over that baseline's.
struct FailureAxis {
    const char* name;      // "distance", "offset", "neighbour", "shape"
    const char* key;       // e.g. "neighbour.gap_radii"
    const char* baseline;  // a number written as text, or a word ("infinite", "none", "sphere")
    const char* cause;     // "parallax", "moved object", "inter-object", "harder shape" (the shape's
                           // whole growth; its self-interaction is told apart per pixel, stability.h)
};
const std::vector<FailureAxis>& failure_axes();
// The axis named `name`, or null.
const FailureAxis* find_failure_axis(const std::string& name);

// The failure axes' largest value, sphere radii: an environment's radius (distance, offset_distance)
// lies in (1, kMaxFailureRadii], an offset in [0, it], a gap in (0, it].
inline constexpr double kMaxFailureRadii = 1e6;
// Whether an environment of `radii` sphere radii can hold the sphere: (1, kMaxFailureRadii].
inline bool environment_radii_ok(double radii) { return radii > 1.0 && radii <= kMaxFailureRadii; }

// What the offset and shape axes need besides their values.
struct FailureAxisSettings {
    double offset_distance = 8.0;  // "offset": the environment's radius, in sphere radii, (1, 1e6]
    std::string base_dir = ".";    // "shape": the directory a mesh file value is relative to
};

// The scene with its environment on a sphere of `radii` sphere radii: centred on the sphere, or, if
// the eye would be outside, on the point of the segment from the sphere to the eye that leaves the
// eye and the sphere equally far inside. Throws InputError if no point can hold both.
Scene nearby_environment_placement(Scene scene, double radii);

// The base scene (a sphere as object 0) varied along `axis` to `value`:
// - "distance": "infinite" or a number of sphere radii > 1 (nearby_environment_placement);
// - "offset": the glass and the camera moved together this many radii (>= 0) to the camera's right
//   inside an environment of settings.offset_distance radii placed about the unmoved glass, so the
//   image a cube map gives does not change while the world's does;
// - "neighbour": "none" or the gap (> 0 radii) between the glass and a chrome sphere of its radius
//   to the camera's right and 45 degrees behind it (reflected in the glass and seen through it);
// - "shape": "sphere", or a closed mesh at the sphere's place and scale: a file path (relative to
//   settings.base_dir) or {"file": path, "rotate_deg": [x, y, z]}.
// The result is validated as a scene; InputError names the axis and the value.
Scene failure_scene(const Scene& base, const std::string& axis, const nlohmann::json& value,
                    const FailureAxisSettings& settings = {});

// The value as a point's params hold it: a shape's mesh by its file's stem ("torus"), else itself.
nlohmann::json failure_axis_label(const std::string& axis, const nlohmann::json& value);

}  // namespace glassbench
