#include "glassbench/experiments/sweep_spec.h"

#include "glassbench/scene/scene_overrides.h"

#include "glassbench/experiments/sweep.h"

#include <charconv>
#include <climits>
#include <cstring>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "glassbench/core/error.h"
#include "glassbench/core/input_file.h"
#include "glassbench/core/json_file.h"
#include "glassbench/scene/scene_file.h"
#include "glassbench/scene/validate.h"

namespace fs = std::filesystem;

namespace glassbench {

namespace {
// The product's points, each skipped one recorded in `skipped` (if given) instead.
std::vector<SweepPoint> expand_points(const SweepSpec& spec, std::vector<SkippedPoint>* skipped);
}  // namespace

std::uint64_t fnv1a64(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string hex64(std::uint64_t value) { return fmt::format("{:016x}", value); }

void set_json_path(nlohmann::json& document, const std::string& path, const nlohmann::json& value) {
    apply_scene_overrides(document, {SceneOverride{path, value, fmt::format("axis path \"{}\"", path)}});
}

namespace {

nlohmann::json base_scene_document(const JsonReader& top, const std::string& base_dir, std::string& scene_dir) {
    const auto& v = top.raw("scene");
    if (v.is_object()) {
        scene_dir = base_dir;
        return v;
    }
    if (!v.is_string()) top.fail("scene", "expected a scene file path or an inline scene object, got " + describe_json(v));
    const std::string path = (fs::path(base_dir) / v.get<std::string>()).lexically_normal().string();
    const std::string dir = fs::path(path).parent_path().string();
    scene_dir = dir.empty() ? "." : dir;
    return read_json_file(path, JsonLimits{1u << 20, 32});
}

// The "scene" axis: each value a scene file (relative to the spec), read once.
void load_axis_scenes(const JsonReader& a, const std::string& spec_dir, SweepAxis& axis) {
    for (const auto& v : axis.values) {
        if (!v.is_string() || v.get<std::string>().empty()) a.fail("values", "the scene axis takes scene file paths, got " + describe_json(v));
        const std::string path = (fs::path(spec_dir) / v.get<std::string>()).lexically_normal().string();
        const std::string dir = fs::path(path).parent_path().string();
        axis.scenes.push_back(read_json_file(path, JsonLimits{1u << 20, 32}));
        axis.scene_dirs.push_back(dir.empty() ? "." : dir);
    }
}

void parse_axes(const JsonReader& top, const std::string& spec_dir, SweepSpec& spec) {
    const auto& axes = top.raw("axes");
    if (!axes.is_array() || axes.empty()) top.fail("axes", "expected a non-empty array of {\"path\", \"values\"}");
    for (std::size_t k = 0; k < axes.size(); ++k) {
        const JsonReader a(axes[k], spec.source, fmt::format("axes[{}]", k));
        SweepAxis axis;
        axis.variants = a.has("variants");
        const std::string list = axis.variants ? "variants" : "values";
        if (axis.variants == a.has("values")) a.fail("", "give path and values, builtin and values, or variants");
        if (a.has("builtin")) {
            std::vector<std::string> names;
            for (const FailureAxis& f : failure_axes()) names.push_back(f.name);
            axis.builtin = a.choice("builtin", "", names);
            if (axis.builtin == "offset")
                axis.failure.offset_distance = a.number("offset_distance", axis.failure.offset_distance,
                                                        environment_radii_ok, "must be in (1, 1e6] sphere radii");
            axis.failure.base_dir = spec_dir;
        } else if (!axis.variants) {
            axis.path = a.string("path", "");
            if (axis.path.empty()) a.fail("path", "must be a dotted scene path such as \"material.ior\"");
        }
        if (!a.raw(list).is_array() || a.raw(list).empty()) a.fail(list, "expected a non-empty array");
        for (const auto& v : a.raw(list)) {
            if (axis.variants && (!v.is_object() || v.empty()))
                a.fail(list, "every variant must be a non-empty object {\"path\": value, ...}");
            axis.values.push_back(v);
        }
        a.finish();
        if (axis.path == "scene") load_axis_scenes(a, spec_dir, axis);
        spec.axes.push_back(std::move(axis));
    }
}

}  // namespace

SweepSpec parse_sweep_spec(const nlohmann::json& document, const std::string& source, const std::string& base_dir,
                           const std::vector<SceneOverride>& overrides) {
    SweepSpec spec;
    spec.source = source;
    spec.overrides = overrides;
    const JsonReader top(document, source, "");
    if (!top.has("scene")) top.fail("scene", "missing: a scene file path or an inline scene object");
    spec.base_scene = base_scene_document(top, base_dir, spec.base_dir);
    parse_axes(top, base_dir, spec);
    spec.raster_frames = static_cast<int>(top.integer("raster_frames", spec.raster_frames, 1, 1000));
    if (top.has("thresholds")) {
        const auto& t = top.raw("thresholds");
        if (!t.is_array()) top.fail("thresholds", "expected an array of numbers > 0");
        spec.thresholds.clear();
        for (const auto& v : t) {
            if (!v.is_number() || v.get<double>() <= 0.0) top.fail("thresholds", "expected an array of numbers > 0");
            spec.thresholds.push_back(v.get<double>());
        }
    }
    if (top.has("truth")) {
        spec.truth = top.raw("truth");
        if (!spec.truth.is_object()) top.fail("truth", "expected an object of reference settings, e.g. {\"spp\": 64}");
    }
    const std::size_t max_points = 100000;
    std::size_t count = 1;
    for (const auto& a : spec.axes) {
        count *= a.values.size();
        if (count > max_points) top.fail("axes", fmt::format("the sweep has more than {} points", max_points));
    }
    top.finish();
    std::string scenes = spec.base_scene.dump();
    for (const auto& a : spec.axes)
        for (const auto& s : a.scenes) scenes += s.dump();
    for (const auto& o : overrides) scenes += o.path + "=" + o.value.dump() + "\n";
    // Every point's scene is validated up front; the user shaders the points draw with are keyed by
    // their bytes, so shards run with an edited shader do not merge.
    std::map<std::string, std::string> shaders;
    const std::vector<SweepPoint> points = expand_points(spec, &spec.skipped);
    if (points.empty()) top.fail("axes", fmt::format("every point is left out: {}", spec.skipped.front().why));
    for (const SweepPoint& p : points)
        if (!p.scene.raster.shader.empty()) {
            const std::string path = fs::absolute(resolve_path(p.scene, p.scene.raster.shader)).lexically_normal().string();
            if (!shaders.count(path)) shaders[path] = hex64(hash_input_file(path, "a shader file"));
        }
    for (const auto& [path, hash] : shaders) scenes += "shader " + path + " " + hash + "\n";
    spec.hash = fnv1a64(document.dump() + scenes);
    return spec;
}

std::string sweep_spec_dir(const std::string& path) {
    const std::string dir = fs::path(path).parent_path().string();
    return dir.empty() ? "." : dir;
}

SweepSpec load_sweep_spec(const std::string& path, const std::vector<SceneOverride>& overrides) {
    return parse_sweep_spec(read_json_file(path), path, sweep_spec_dir(path), overrides);
}

namespace {

// The built-in failure axes, in the spec's order, on the point's scene and its truth alike (each
// builds from the scene the path axes made, so they cross with every other axis).
void apply_builtin_axes(const SweepSpec& spec, const std::vector<std::size_t>& pick, const std::string& where, SweepPoint& p) {
    for (std::size_t k = 0; k < spec.axes.size(); ++k) {
        const SweepAxis& a = spec.axes[k];
        if (a.builtin.empty()) continue;
        try {
            p.scene = failure_scene(p.scene, a.builtin, a.values[pick[k]], a.failure);
            p.truth = failure_scene(p.truth, a.builtin, a.values[pick[k]], a.failure);
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}: axes[{}]: {}", where, k, e.what()));
        }
    }
}

std::vector<SweepPoint> expand_points(const SweepSpec& spec, std::vector<SkippedPoint>* skipped) {
    std::size_t count = 1;
    for (const auto& a : spec.axes) count *= a.values.size();
    std::vector<SweepPoint> points;
    points.reserve(count);
    for (std::size_t index = 0; index < count; ++index) {
        SweepPoint p;
        p.index = index;
        p.params = nlohmann::json::object();
        nlohmann::json doc = spec.base_scene;
        std::string base_dir = spec.base_dir;
        std::size_t rest = index;
        std::vector<std::size_t> pick(spec.axes.size());
        for (std::size_t k = spec.axes.size(); k-- > 0;) {
            pick[k] = rest % spec.axes[k].values.size();
            rest /= spec.axes[k].values.size();
        }
        for (std::size_t k = 0; k < spec.axes.size(); ++k)  // a scene axis first: the others apply to its scene
            if (!spec.axes[k].scenes.empty()) {
                doc = spec.axes[k].scenes[pick[k]];
                base_dir = spec.axes[k].scene_dirs[pick[k]];
                p.params["scene"] = spec.axes[k].values[pick[k]];
            }
        try {
            apply_scene_overrides(doc, spec.overrides);
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}: {}", spec.source, e.what()));
        }
        for (std::size_t k = 0; k < spec.axes.size(); ++k) {
            if (!spec.axes[k].scenes.empty() || !spec.axes[k].builtin.empty()) continue;
            const auto& value = spec.axes[k].values[pick[k]];
            const nlohmann::json settings = spec.axes[k].variants ? value : nlohmann::json{{spec.axes[k].path, value}};
            for (const auto& item : settings.items()) {
                try {
                    set_json_path(doc, item.key(), item.value());
                } catch (const InputError& e) {
                    throw InputError(fmt::format("{}: axes[{}]: {}", spec.source, k, e.what()));
                }
                p.params[item.key()] = item.value();
            }
        }
        for (std::size_t k = 0; k < spec.axes.size(); ++k)
            if (!spec.axes[k].builtin.empty())
                p.params[find_failure_axis(spec.axes[k].builtin)->key] =
                    failure_axis_label(spec.axes[k].builtin, spec.axes[k].values[pick[k]]);
        const std::string where = fmt::format("{} (point {}: {})", spec.source, index, p.params.dump());
        p.scene = parse_scene(doc, where, base_dir);
        for (const auto& item : spec.truth.items()) set_json_path(doc, "reference." + item.key(), item.value());
        p.truth = parse_scene(doc, where + " truth", base_dir);
        apply_builtin_axes(spec, pick, where, p);
        // A spec that sets the truth's sampling or a point's ssaa itself keeps what it set.
        if (!spec.truth.contains("sampling") && !p.params.contains("raster.ssaa")) match_footprints(p.truth, p.scene);
        const std::string why = method_cannot_draw(p.scene, p.scene.raster.method);
        if (!why.empty()) {
            if (skipped) skipped->push_back({p.index, p.params, why});
            continue;
        }
        points.push_back(std::move(p));
    }
    return points;
}

}  // namespace

std::vector<SweepPoint> sweep_points(const SweepSpec& spec) { return expand_points(spec, nullptr); }

void parse_shard(const std::string& text, int& i, int& n) {
    const auto slash = text.find('/');
    try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        std::size_t used = 0;
        i = std::stoi(text.substr(0, slash), &used);
        if (used != slash) throw std::invalid_argument("junk");
        n = std::stoi(text.substr(slash + 1), &used);
        if (used != text.size() - slash - 1) throw std::invalid_argument("junk");
    } catch (const std::exception&) {
        throw InputError(fmt::format("--shard: expected i/N such as 0/4, got \"{}\"", text));
    }
    if (n < 1 || i < 0 || i >= n) throw InputError(fmt::format("--shard: need 0 <= i < N, got {}/{}", i, n));
}

namespace {

// The value of a set variable as a decimal integer in [0, INT_MAX] (no sign, space or suffix).
int environment_integer(const VariableLookup& lookup, const char* name) {
    const char* text = lookup(name);
    if (!text) throw InputError(fmt::format("--shard auto: {} is not set", name));
    const char* end = text + std::strlen(text);
    long long value = -1;
    const auto [stop, ec] = std::from_chars(text, end, value);
    if (stop != end || stop == text || (ec != std::errc() && ec != std::errc::result_out_of_range))
        throw InputError(fmt::format("--shard auto: {}=\"{}\" is not a decimal integer", name, text));
    if (ec == std::errc::result_out_of_range || value < 0 || value > INT_MAX)
        throw InputError(fmt::format("--shard auto: {}={} is outside [0, {}]", name, text, INT_MAX));
    return static_cast<int>(value);
}

// A pair of variables of which either is set: both must be.
void require_pair(const VariableLookup& lookup, const char* first, const char* second) {
    for (const auto& [set, unset] : {std::pair{first, second}, std::pair{second, first}})
        if (lookup(set) && !lookup(unset)) throw InputError(fmt::format("--shard auto: {} is set but {} is not", set, unset));
}

}  // namespace

void shard_from_environment(const VariableLookup& lookup, int& i, int& n) {
    const auto count_of = [&](const char* name) {
        const int count = environment_integer(lookup, name);
        if (count < 1) throw InputError(fmt::format("--shard auto: {}={} must be at least 1", name, count));
        return count;
    };
    if (lookup("GLASSBENCH_SHARD_INDEX") || lookup("GLASSBENCH_SHARD_COUNT")) {
        require_pair(lookup, "GLASSBENCH_SHARD_INDEX", "GLASSBENCH_SHARD_COUNT");
        i = environment_integer(lookup, "GLASSBENCH_SHARD_INDEX");
        n = count_of("GLASSBENCH_SHARD_COUNT");
        if (i >= n) throw InputError(fmt::format("--shard auto: GLASSBENCH_SHARD_INDEX={} must be below GLASSBENCH_SHARD_COUNT={}", i, n));
        return;
    }
    if (!lookup("SLURM_ARRAY_TASK_ID") && !lookup("SLURM_ARRAY_TASK_COUNT"))
        throw InputError("--shard auto: neither GLASSBENCH_SHARD_INDEX/GLASSBENCH_SHARD_COUNT nor a Slurm array task's "
                         "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT is set");
    require_pair(lookup, "SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT");
    const int id = environment_integer(lookup, "SLURM_ARRAY_TASK_ID");
    const int count = count_of("SLURM_ARRAY_TASK_COUNT");
    const int min = environment_integer(lookup, "SLURM_ARRAY_TASK_MIN");
    const int max = environment_integer(lookup, "SLURM_ARRAY_TASK_MAX");
    // Task ids min..max are the shards 0..count-1 only if the array is that range, every id once.
    if (static_cast<long long>(max) - min + 1 != count)
        throw InputError(fmt::format("--shard auto: the Slurm array must be a range without gaps or steps such as --array=0-{}, "
                                     "got SLURM_ARRAY_TASK_MIN={} SLURM_ARRAY_TASK_MAX={} SLURM_ARRAY_TASK_COUNT={}",
                                     count - 1, min, max, count));
    if (id < min) throw InputError(fmt::format("--shard auto: SLURM_ARRAY_TASK_ID={} is below SLURM_ARRAY_TASK_MIN={}", id, min));
    if (id > max) throw InputError(fmt::format("--shard auto: SLURM_ARRAY_TASK_ID={} is above SLURM_ARRAY_TASK_MAX={}", id, max));
    i = id - min;
    n = count;
}

std::vector<SweepPoint> shard_points(const std::vector<SweepPoint>& points, int i, int n) {
    std::vector<SweepPoint> out;
    for (const auto& p : points)
        if (static_cast<int>(p.index % static_cast<std::size_t>(n)) == i) out.push_back(p);
    return out;
}

std::string reference_cache_key(const Scene& scene) {
    nlohmann::json j = scene_to_json(scene);
    j.erase("raster");
    // The raster's empirical Fresnel is not the truth's.
    if (j.contains("material")) j["material"].erase("fresnel_approx");
    if (j.contains("objects"))
        for (auto& o : j["objects"]) o["material"].erase("fresnel_approx");
    j["base_dir"] = fs::absolute(scene.base_dir).lexically_normal().string();
    // The files the truth reads are keyed by their bytes: a replaced env.exr renders a new truth.
    nlohmann::json contents = nlohmann::json::object();
    std::vector<std::string> files{scene.environment.equirect, scene.material().normal_map.image};
    files.insert(files.end(), scene.environment.faces.begin(), scene.environment.faces.end());
    for (const auto& f : files)
        if (!f.empty()) contents[f] = hex64(hash_input_file(resolve_path(scene, f), "an image"));
    for (const ObjectSettings& o : scene.objects)
        if (o.shape == ShapeKind::mesh) contents[o.mesh.file] = hex64(hash_input_file(resolve_path(scene, o.mesh.file), "a mesh file"));
    j["file_contents"] = contents;
    return hex64(fnv1a64(j.dump()));
}

}  // namespace glassbench
