// Sweep specifications: a base scene and axes to vary, expanded into a deterministic list of
// points (the Cartesian product, first axis slowest), sharded for independent processes.
// Each point is the base scene's JSON with the axes' values set at their JSON paths, validated
// as a scene. Depends on the scene library and nlohmann-json; format in docs/experiments.md.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/experiments/failure_scenes.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/scene_overrides.h"

namespace glassbench {

// One axis: one path and its values, "variants", each an object {path: value, ...} setting
// several paths together (e.g. a method with its own settings), or a built-in failure axis
// (failure_scenes.h) that builds each point's scene from the point's other settings.
struct SweepAxis {
    std::string path;                   // dotted JSON path into the scene, e.g. "material.ior"; "scene": the
                                        // values are scene files, each point starting from one of them
    std::vector<nlohmann::json> values;  // the values it takes, in order (variants: the objects)
    bool variants = false;              // values are {path: value} objects
    std::vector<nlohmann::json> scenes;  // path "scene": each value's scene document
    std::vector<std::string> scene_dirs; // ... and the directory its relative paths resolve against
    std::string builtin;                // a failure axis's name ("distance", "offset", "neighbour", "shape"), else empty
    FailureAxisSettings failure;        // ... its offset_distance, and the spec's directory for mesh files
};

// A point of the product left out because its method cannot draw its scene (method_cannot_draw:
// sphere-exact on a mesh), so that a scene axis and a method axis can cross.
struct SkippedPoint {
    std::size_t index = 0;              // position in the full product
    nlohmann::json params;              // the axes' values
    std::string why;                    // method_cannot_draw's reason
};

struct SweepSpec {
    std::string source;                 // the spec file, for messages
    std::string base_dir;               // directory relative scene paths resolve against
    nlohmann::json base_scene;          // the base scene document (before axes are applied)
    std::vector<SweepAxis> axes;        // varied in order; the first varies slowest
    int raster_frames = 5;              // frames timed per raster point (median reported), [1, 1000]
    std::vector<double> thresholds{0.01, 0.05, 0.1};  // error thresholds for "% pixels over"
    nlohmann::json truth = nlohmann::json::object();  // reference settings of the ground truth, over the scene's
    std::vector<SceneOverride> overrides;  // the command line's --set/--size: every point's scene, before the axes
    std::uint64_t hash = 0;             // hash of the whole spec: shards of one sweep share it
    std::vector<SkippedPoint> skipped;  // the product's points left out, in index order
};

struct SweepPoint {
    std::size_t index = 0;              // position in the full product, stable across shards
    nlohmann::json params;              // {"material.ior": 1.33, ...} the axes' values
    Scene scene;                        // the validated scene of this point
    Scene truth;                        // the same scene with the spec's truth reference settings
};

// Reads and validates a sweep spec; every axis value must yield a valid scene (errors name the
// spec, the axis and the value). `overrides` patch every point's scene document (the base scene or
// a scene axis's file) before the axes set their values, so an axis has the last word on its path;
// they are part of the spec's hash, so shards run with different overrides do not merge.
SweepSpec load_sweep_spec(const std::string& path, const std::vector<SceneOverride>& overrides = {});
// The directory a spec file's relative paths resolve against: its own ("." for a bare name).
std::string sweep_spec_dir(const std::string& path);
SweepSpec parse_sweep_spec(const nlohmann::json& document, const std::string& source, const std::string& base_dir,
                           const std::vector<SceneOverride>& overrides = {});

// Every point of the sweep, in index order, without the skipped ones (their indices are gaps).
std::vector<SweepPoint> sweep_points(const SweepSpec& spec);

// Shard `i` of `n` (0 <= i < n): the points whose index % n == i. Parses "i/n" with `parse_shard`.
std::vector<SweepPoint> shard_points(const std::vector<SweepPoint>& points, int i, int n);
void parse_shard(const std::string& text, int& i, int& n);

// An environment variable's value by name, null when unset: std::getenv's contract, a parameter so
// that shard_from_environment is testable without the process's environment.
using VariableLookup = std::function<const char*(const char*)>;

// `--shard auto`: shard `i` of `n` from the environment. The generic pair GLASSBENCH_SHARD_INDEX /
// GLASSBENCH_SHARD_COUNT wins when either is set, since it is only ever set on purpose, while a
// Slurm array task's variables reach every process inside it. Otherwise a Slurm array task:
// i = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN, n = SLURM_ARRAY_TASK_COUNT, the array a range
// without gaps or steps (--array=0-3 or 1-4, any %limit). Throws InputError naming the variable
// that is missing, not a decimal integer, or out of range; docs/experiments.md ("Schedulers").
void shard_from_environment(const VariableLookup& lookup, int& i, int& n);

// Sets a dotted path in a JSON document by the scene overrides' rule (apply_scene_overrides:
// intermediate objects created, a number indexes an array element that exists, "objects.1.center").
void set_json_path(nlohmann::json& document, const std::string& path, const nlohmann::json& value);

// 64-bit FNV-1a of a string; stable across runs and machines (cache keys, spec identity).
std::uint64_t fnv1a64(const std::string& text);
std::string hex64(std::uint64_t value);

// The key of what the reference image depends on: the scene without its raster settings and
// without the empirical Fresnel parameters (which only the raster uses), with the bytes of the
// files it reads (environment images, normal map), so a file replaced under the same name is a new key.
std::string reference_cache_key(const Scene& scene);

}  // namespace glassbench
