#include "glassbench/experiments/stability.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <utility>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/compare/heatmap.h"
#include "glassbench/core/image.h"
#include "glassbench/raster/raster.h"
#include "glassbench/scene/camera.h"
#include "glassbench/experiments/failure_scenes.h"
#include "glassbench/experiments/sweep.h"
#include "glassbench/experiments/sweep_charts.h"
#include "glassbench/scene/triangle_mesh.h"
#include "sweep_detail.h"

namespace glassbench {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

// The axes of a method's own limits and the parameter each varies (its key in a point's params);
// the failure axes (failure_scenes.h) follow them.
const std::pair<const char*, const char*> kLimitAxes[] = {
    {"ior", "material.ior"}, {"view", "camera.view"}, {"tessellation", "sphere.tessellation.segments"}};

// An axis value as text, to match it against a baseline.
std::string value_text(const ojson& v) { return v.is_string() ? v.get<std::string>() : fmt::format("{}", v.get<double>()); }

const char* axis_key(const std::string& axis) {
    for (const auto& [name, key] : kLimitAxes)
        if (axis == name) return key;
    if (const FailureAxis* f = find_failure_axis(axis)) return f->key;
    throw Error("stability: no axis named " + axis);
}

// An axis value's place in its axis's order: a number itself, a word ("infinite", "none") beyond
// every number.
double axis_order(const ojson& value) { return value.is_number() ? value.get<double>() : INFINITY; }

// The camera aimed at the silhouette point above the sphere's centre (the tangent point in the
// plane of the view and up vectors), where incidence is grazing, with a narrow field of view.
Scene rim_view(Scene s, double fov_deg) {
    const glm::dvec3 c = s.sphere().center, eye = s.camera.eye;
    const double d = glm::length(eye - c), r = s.sphere().radius;
    const glm::dvec3 a = (eye - c) / d;
    const glm::dvec3 u = glm::normalize(s.camera.up - glm::dot(s.camera.up, a) * a);
    const double cos_phi = r / d, sin_phi = std::sqrt(std::max(0.0, 1.0 - cos_phi * cos_phi));
    s.camera.target = c + r * (cos_phi * a + sin_phi * u);
    s.camera.fov_y = fov_deg;
    return s;
}

FailureAxisSettings offset_settings(const StabilityOptions& o) {
    FailureAxisSettings settings;
    settings.offset_distance = o.offset_distance;
    return settings;
}

void check_options(const Scene& scene, const StabilityOptions& o) {
    if (scene.material().kind != MaterialKind::glass)
        throw InputError(scene.source + ": material.kind: the stability sweep needs glass");
    for (const auto& m : o.methods) check_raster_method(m, scene, "stability: --method");
    for (double n : o.iors)
        if (!(n > 0) || !std::isfinite(n)) throw InputError(fmt::format("stability: --ior: {} is not a positive index", n));
    for (int s : o.segments)
        if (s < 4 || s > 4096) throw InputError(fmt::format("stability: --segments: {} must be in [4, 4096]", s));
    for (double k : o.distances) {
        if (!environment_radii_ok(k)) throw InputError(fmt::format("stability: --distance: {} must be in (1, 1e6] sphere radii", k));
        try {
            failure_scene(scene, "distance", k);  // throws if the eye and the sphere cannot both fit
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}: stability: --distance: {}", scene.source, e.what()));
        }
    }
    if (!o.offsets.empty() && !environment_radii_ok(o.offset_distance))
        throw InputError(fmt::format("stability: --offset-distance: {} must be in (1, 1e6] sphere radii", o.offset_distance));
    for (double k : o.offsets) {
        if (!(k > 0.0 && std::isfinite(k))) throw InputError(fmt::format("stability: --offset: {} must be > 0 sphere radii", k));
        try {
            failure_scene(scene, "offset", k, offset_settings(o));
        } catch (const InputError&) {
            throw InputError(fmt::format("{}: stability: --offset: {} radii takes the eye or the sphere out of the environment "
                                         "of {} radii", scene.source, k, o.offset_distance));
        }
    }
    for (double g : o.gaps) {
        if (!(g > 0.0 && std::isfinite(g))) throw InputError(fmt::format("stability: --gap: {} must be > 0 sphere radii", g));
        failure_scene(scene, "neighbour", g);  // a finite environment must hold the neighbour too
    }
    sweep_detail::check_truth_spp(o.truth_spp, "stability: --truth-spp");
    if (o.size < 0 || o.size > 4096) throw InputError(fmt::format("stability: --size: {} must be in [0, 4096]", o.size));
}

// The failure map's classes, most severe first (a pixel shows the first that applies); the map's
// legend lists them in this order. Colours are written as they are (no sRGB encoding).
enum FailureClass { kNonFinite, kUndefined, kTir, kClamped, kOverThreshold, kObject, kBackground };

const std::vector<MapCategory>& failure_classes() {
    static const std::vector<MapCategory> classes{
        {{1, 0, 1}, "NaN / Inf"},       {{1, 0, 0}, "undefined direction"}, {{0, 1, 1}, "total internal reflection"},
        {{0.2f, 0.3f, 1}, "Fresnel clamped"}, {{1, 0.55f, 0}, "|error| over threshold"}, {{0.25f, 0.25f, 0.25f}, "object, fine"},
        {{0, 0, 0}, "background, fine"}};
    return classes;
}

FailureClass failure_class(const Image& a, const Image& truth, int x, int y, double threshold) {
    const auto ch = [&](const Image& im, const char* name) {
        const int c = im.channel_index(name);
        return c < 0 ? 0.0f : im.at(x, y, c);
    };
    float worst = 0.0f;
    bool nonfinite = false;
    for (int c = 0; c < 3; ++c) {
        const float v = a.at(x, y, c);
        nonfinite = nonfinite || !std::isfinite(v);
        if (std::isfinite(v)) worst = std::max(worst, std::abs(v - truth.at(x, y, c)));
    }
    if (nonfinite) return kNonFinite;
    if (ch(a, "undefined") > 0) return kUndefined;
    if (ch(a, "tir") > 0) return kTir;
    if (ch(a, "fresnel_clamped") > 0) return kClamped;
    if (worst > threshold) return kOverThreshold;
    return ch(a, "coverage") > 0 ? kObject : kBackground;
}

void write_failure_map(const Image& a, const Image& truth, const ojson& row, double threshold, const std::string& path) {
    Image map(a.width, a.height, {"R", "G", "B"});
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const MapCategory& c = failure_classes()[failure_class(a, truth, x, y, threshold)];
            for (int k = 0; k < 3; ++k) map.at(x, y, k) = c.rgb[k];
        }
    HeatmapOptions legend;
    legend.title = fmt::format("{}: failures", row.value("method", std::string("?")));
    PngOptions png;
    png.srgb = false;  // category colours, not radiance
    write_png(path, render_category_map(map, failure_classes(), legend), png);
}

// The subject's pixels (object 0, full coverage) split by what the truth's light did there, from
// the reference's met layers (reference.h): "self" where paths that met the subject again after
// leaving it carry most (> 1/2) of the pixel's radiance, "inter" where paths that met another
// object do, "direct" where neither carries more than 1/20; the rest is in no class. Per class the
// pixel count and the mean |error| (the mean of R, G, B), so that a shape's self-interaction is told
// from its other difficulties on the same image.
ojson interaction_split(const Image& approx, const Image& truth) {
    const int cov = truth.channel_index("coverage"), id = truth.channel_index("object_id");
    const int self = truth.channel_index("self_interaction.R"), inter = truth.channel_index("inter_object.R");
    struct Sum {
        long long pixels = 0;
        double error = 0.0;
    } sums[3];
    if (cov < 0 || self < 0 || inter < 0) return nullptr;  // a truth without the layers
    for (int y = 0; y < truth.height; ++y)
        for (int x = 0; x < truth.width; ++x) {
            if (truth.at(x, y, cov) < 0.999f || (id >= 0 && truth.at(x, y, id) != 0.0f)) continue;
            double total = 0.0, met_self = 0.0, met_inter = 0.0, error = 0.0;
            bool finite = true;
            for (int c = 0; c < 3; ++c) {
                total += truth.at(x, y, c), met_self += truth.at(x, y, self + c), met_inter += truth.at(x, y, inter + c);
                finite = finite && std::isfinite(approx.at(x, y, c));
                error += std::abs(double(approx.at(x, y, c)) - truth.at(x, y, c)) / 3.0;
            }
            if (!finite || !(total > 0.0)) continue;
            const int k = met_self > 0.5 * total ? 0 : met_inter > 0.5 * total ? 1 : std::max(met_self, met_inter) <= 0.05 * total ? 2 : -1;
            if (k >= 0) ++sums[k].pixels, sums[k].error += error;
        }
    ojson out = ojson::object();
    const char* names[3] = {"self", "inter", "direct"};
    for (int k = 0; k < 3; ++k)
        out[names[k]] = {{"pixels", sums[k].pixels},
                         {"error", sums[k].pixels > 0 ? ojson(sums[k].error / static_cast<double>(sums[k].pixels)) : ojson(nullptr)}};
    return out;
}

// The split's excess error where the truth's light met an object again (class "self" or "inter")
// over where it met none, or -infinity when either class has fewer than kMinClassPixels pixels.
constexpr long long kMinClassPixels = 8;  // below this a class's mean is one or two pixels' noise
double met_excess(const ojson& split, const char* met) {
    if (split.is_null() || split[met]["pixels"].get<long long>() < kMinClassPixels ||
        split["direct"]["pixels"].get<long long>() < kMinClassPixels)
        return -INFINITY;
    return split[met]["error"].get<double>() - split["direct"]["error"].get<double>();
}

// Why a point fails (empty: it does not). finest_error: the error at the finest mesh of its method;
// baseline_error: its method's error at its growth axis's baseline (failure_axes); split: its
// interaction_split.
std::vector<std::string> reasons(const ojson& row, const StabilityOptions& o, double finest_error, double baseline_error,
                                 const ojson& split) {
    std::vector<std::string> out;
    const auto count = [&](const char* key) { return row["counts"].value(key, 0.0); };
    if (count("nan") + count("inf") > 0) out.push_back("NaN/Inf");
    if (count("undefined") > 0) out.push_back("undefined directions");
    const double object = row["stats"].contains("object") ? row["stats"]["object"].value("pixels", 0.0) : 0.0;
    if (object > 0 && count("fresnel_clamped") > o.clamp_fraction * object) out.push_back("clamp saturation");
    const double error = sweep_error(row);
    if (error > o.error_threshold) out.push_back("error over threshold");
    if (row["params"]["axis"] == "tessellation" && error > o.facet_factor * finest_error) out.push_back("facets");
    // Along a growth axis nothing but the axis's value changes, so what the error gains over the
    // baseline is that failure's alone; it fails the point when the growth exceeds the threshold.
    if (const FailureAxis* g = find_failure_axis(row["params"]["axis"]); g && error - baseline_error > o.error_threshold)
        out.push_back(g->cause);
    // On any image: where the truth's light met the subject again (a non-convex shape) or met a
    // neighbour, the error exceeds the error where it met nothing by more than the threshold.
    if (met_excess(split, "self") > o.error_threshold) out.push_back("self-reflection");
    if (met_excess(split, "inter") > o.error_threshold && std::find(out.begin(), out.end(), "inter-object") == out.end())
        out.push_back("inter-object");
    return out;
}

}  // namespace

namespace {

// A shipped mesh's file as run_stability writes it, the torus tilted 70 degrees about X so that the
// default camera sees through its hole.
nlohmann::json shipped_shape(const std::string& name, const std::string& out_dir) {
    const std::string file = fs::absolute(fs::path(out_dir) / "meshes" / (name + ".obj")).lexically_normal().string();
    return {{"file", file}, {"rotate_deg", name == "torus" ? std::vector<double>{70, 0, 0} : std::vector<double>{0, 0, 0}}};
}

// The shape axis needs a program that draws meshes and a material without a (sphere-UV) normal map.
bool shapes_apply(const Scene& base, const std::string& method) {
    return method != "sphere-exact" && !base.material().normal_map.enabled();
}

}  // namespace

std::vector<SweepPoint> stability_points(const Scene& scene, const StabilityOptions& options) {
    check_options(scene, options);
    std::vector<std::string> methods = options.methods;
    if (methods.empty())
        for (const auto& m : raster_method_names())  // the user's shader when the scene names one
            if (m != "background" && (m != kUserShaderMethod || !scene.raster.shader.empty())) methods.push_back(m);
    Scene base = scene;
    if (options.size > 0) base.camera.width = base.camera.height = options.size;
    std::vector<SweepPoint> points;
    const auto add = [&](const std::string& method, const char* axis, const ojson& value, Scene s) {
        s.raster.method = method;
        SweepPoint p;
        p.index = points.size();
        p.params = ojson{{"axis", axis}, {"raster.method", method}, {axis_key(axis), value}};
        p.truth = s;
        p.truth.reference.spp = options.truth_spp;
        p.truth.reference.geometry = GeometryMode::analytic;
        match_footprints(p.truth, s);
        p.scene = std::move(s);
        points.push_back(std::move(p));
    };
    for (const auto& m : methods) {
        for (double n : options.iors) {
            Scene s = base;
            s.material().ior = n;
            s.material().dispersion.reset();  // one index per point, so the axis reads directly
            add(m, "ior", n, s);
        }
        if (options.grazing)
            for (double fov : {20.0, 8.0}) add(m, "view", fmt::format("rim {}deg", fov), rim_view(base, fov));
        for (int seg : options.segments) {
            Scene s = base;
            s.raster.geometry = GeometryMode::mesh;
            s.sphere().segments = seg;
            s.sphere().rings = std::max(2, seg / 2);
            add(m, "tessellation", seg, s);
        }
        const auto failure = [&](const char* axis, const ojson& value, const ojson& label) {
            add(m, axis, label, failure_scene(base, axis, value, offset_settings(options)));
        };
        if (!options.distances.empty()) failure("distance", "infinite", "infinite");
        for (double k : options.distances) failure("distance", k, k);
        if (!options.offsets.empty()) failure("offset", 0.0, 0.0);
        for (double k : options.offsets) failure("offset", k, k);
        if (!options.gaps.empty()) failure("neighbour", "none", "none");
        for (double g : options.gaps) failure("neighbour", g, g);
        if (options.shapes && shapes_apply(base, m)) {
            failure("shape", "sphere", "sphere");
            for (const auto& [name, mesh] : shipped_meshes()) failure("shape", shipped_shape(name, options.out_dir), name);
        }
    }
    return points;
}

namespace {

// Runs of consecutive failing values of one method's axis (in the axis's order) with the union
// of their reasons: the parameter ranges where the method breaks.
ojson failing_ranges(const std::vector<const ojson*>& points) {
    ojson ranges = ojson::array();
    for (std::size_t i = 0; i < points.size(); ++i) {
        if ((*points[i])["fails"].empty()) continue;
        std::size_t j = i;
        std::vector<std::string> why;
        for (; j < points.size() && !(*points[j])["fails"].empty(); ++j)
            for (const auto& r : (*points[j])["fails"])
                if (std::find(why.begin(), why.end(), r.get<std::string>()) == why.end()) why.push_back(r.get<std::string>());
        ranges.push_back({{"from", (*points[i])["value"]}, {"to", (*points[j - 1])["value"]}, {"reasons", why}});
        i = j - 1;
    }
    return ranges;
}

// The method's error at the baseline of the growth axis `axis` (infinity if it has none).
double baseline_error(const ojson& rows, const std::string& method, const std::string& axis) {
    const FailureAxis* g = find_failure_axis(axis);
    if (!g) return INFINITY;
    for (const auto& row : rows)
        if (row["method"] == method && row["params"]["axis"] == axis && value_text(row["params"][axis_key(axis)]) == g->baseline)
            if (const double error = sweep_error(row); std::isfinite(error)) return error;
    return INFINITY;
}

double finest_error(const ojson& rows, const std::string& method) {
    double best_segments = -1, error = INFINITY;
    for (const auto& row : rows)
        if (row["method"] == method && row["params"]["axis"] == "tessellation")
            if (const double e = sweep_error(row); std::isfinite(e)) {
                const double seg = row["params"]["sphere.tessellation.segments"];
                if (seg > best_segments) best_segments = seg, error = e;
            }
    return error;
}

}  // namespace

ojson run_stability(const Scene& scene, const StabilityOptions& options) {
    if (!fs::is_directory(options.out_dir)) throw OutputError(options.out_dir + ": output directory does not exist");
    const std::vector<SweepPoint> points = stability_points(scene, options);
    if (options.shapes) {  // the shape axis's meshes, as the generator writes them
        fs::create_directories(options.out_dir + "/meshes");
        for (const auto& [name, mesh] : shipped_meshes()) write_text_file(options.out_dir + "/meshes/" + name + ".obj", obj_text(mesh));
    }
    EvaluationSettings settings;
    settings.raster_frames = 1;  // stability, not speed: one timed frame after the first
    settings.note = options.note;
    settings.thresholds = {options.error_threshold};
    settings.progress = options.progress;
    const ojson rows = evaluate_points(points, options.out_dir, settings);
    const ojson results{{"spec", {{"source", scene.source}, {"stability", true}}}, {"rows", rows}};
    write_text_file(options.out_dir + "/results.json", results.dump(2) + "\n");
    write_sweep_charts(results, options.out_dir);  // error against the distance and the neighbour's gap among them
    fs::create_directories(options.out_dir + "/failures");
    ojson table = ojson::array();
    std::map<std::string, double> finest;
    for (const auto& row : rows) {
        const std::string method = row["method"], axis = row["params"]["axis"];
        if (!finest.count(method)) finest[method] = finest_error(rows, method);
        const std::string key = axis_key(axis);
        const std::string map = fmt::format("failures/{:05}.png", row["index"].get<std::size_t>());
        const Image approx = read_image(options.out_dir + "/" + row["images"]["approx"].get<std::string>());
        const Image truth = read_image(options.out_dir + "/" + row["images"]["reference"].get<std::string>());
        write_failure_map(approx, truth, row, options.error_threshold, options.out_dir + "/" + map);
        const ojson split = interaction_split(approx, truth);
        const double error = sweep_error(row);
        // The region says whose error it is: the subject's alone beside a neighbour (object.0).
        table.push_back({{"index", row["index"]}, {"method", method}, {"axis", axis}, {"value", row["params"][key]},
                         {"counts", row["counts"]}, {"error", std::isfinite(error) ? ojson(error) : ojson(nullptr)},
                         {"error_region", sweep_error_region(row)},
                         {"interaction", split},
                         {"fails", reasons(row, options, finest[method], baseline_error(rows, method, axis), split)}, {"failure_map", map}});
    }
    ojson summary = ojson::object();
    for (const auto& point : table) {
        const std::string method = point["method"], axis = point["axis"];
        if (summary.contains(method) && summary[method].contains(axis)) continue;
        std::vector<const ojson*> same;
        for (const auto& p : table)
            if (p["method"] == method && p["axis"] == axis) same.push_back(&p);
        if (axis != "view")
            std::stable_sort(same.begin(), same.end(), [](const ojson* a, const ojson* b) { return axis_order((*a)["value"]) < axis_order((*b)["value"]); });
        summary[method][axis] = failing_ranges(same);
    }
    const ojson doc{{"scene", scene.source},
                    {"criteria", {{"error_threshold", options.error_threshold}, {"clamp_fraction", options.clamp_fraction},
                                  {"facet_factor", options.facet_factor}, {"truth_spp", options.truth_spp}}},
                    {"summary", summary},
                    {"points", table}};
    write_text_file(options.out_dir + "/stability.json", doc.dump(2) + "\n");
    return doc;
}

std::string stability_table(const ojson& stability) {
    std::string out = fmt::format("{:<14} {:<13} {}\n", "method", "axis", "breaks at");
    for (const auto& [method, axes] : stability.at("summary").items())
        for (const auto& [axis, ranges] : axes.items()) {
            std::string text;
            for (const auto& r : ranges) {
                std::string why;
                for (const auto& w : r["reasons"]) why += (why.empty() ? "" : ", ") + w.get<std::string>();
                const std::string span = r["from"] == r["to"] ? value_text(r["from"])
                                                              : fmt::format("[{}, {}]", value_text(r["from"]), value_text(r["to"]));
                text += (text.empty() ? "" : "; ") + span + " (" + why + ")";
            }
            out += fmt::format("{:<14} {:<13} {}\n", method, axis, text.empty() ? "-" : text);
        }
    return out;
}

}  // namespace glassbench
