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
#include "glassbench/experiments/sweep.h"
#include "glassbench/experiments/sweep_charts.h"
#include "glassbench/scene/triangle_mesh.h"
#include "sweep_detail.h"

namespace glassbench {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

// The built-in axes and the parameter each varies (its key in a point's params).
const std::pair<const char*, const char*> kAxes[] = {
    {"ior", "material.ior"}, {"view", "camera.view"}, {"tessellation", "sphere.tessellation.segments"},
    {"distance", "environment.distance"}, {"offset", "object.offset_radii"}, {"neighbour", "neighbour.gap_radii"},
    {"shape", "object.shape"}};

// The axes that isolate one of environment mapping's failures: everything but the axis's value is
// the baseline's, so what a method's error gains over its baseline point is that failure's.
struct GrowthAxis {
    const char* axis;
    const char* baseline;  // the baseline point's value (a number written as text, or a word)
    const char* cause;     // the reason a point fails with when its growth exceeds the threshold
};
const GrowthAxis kGrowthAxes[] = {{"distance", "infinite", "parallax"},
                                  {"offset", "0", "moved object"},
                                  {"neighbour", "none", "inter-object"},
                                  {"shape", "sphere", "self-reflection"}};

const GrowthAxis* growth_axis(const std::string& axis) {
    for (const GrowthAxis& g : kGrowthAxes)
        if (axis == g.axis) return &g;
    return nullptr;
}

// An axis value as text, to match it against a baseline.
std::string value_text(const ojson& v) { return v.is_string() ? v.get<std::string>() : fmt::format("{}", v.get<double>()); }

const char* axis_key(const std::string& axis) {
    for (const auto& [name, key] : kAxes)
        if (axis == name) return key;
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

Scene moved_object(const Scene& base, const StabilityOptions& o, double radii);
Scene with_neighbour(const Scene& base, double gap);

void check_options(const Scene& scene, const StabilityOptions& o) {
    if (scene.material().kind != MaterialKind::glass)
        throw InputError(scene.source + ": material.kind: the stability sweep needs glass");
    for (const auto& m : o.methods) check_raster_method(m, scene, "stability: --method");
    for (double n : o.iors)
        if (!(n > 0) || !std::isfinite(n)) throw InputError(fmt::format("stability: --ior: {} is not a positive index", n));
    for (int s : o.segments)
        if (s < 4 || s > 4096) throw InputError(fmt::format("stability: --segments: {} must be in [4, 4096]", s));
    for (double k : o.distances) {
        if (!(k > 1.0 && k <= 1e6)) throw InputError(fmt::format("stability: --distance: {} must be in (1, 1e6] sphere radii", k));
        nearby_environment_placement(scene, k);  // throws if the eye and the sphere cannot both fit
    }
    if (!o.offsets.empty() && !(o.offset_distance > 1.0 && o.offset_distance <= 1e6))
        throw InputError(fmt::format("stability: --offset-distance: {} must be in (1, 1e6] sphere radii", o.offset_distance));
    for (double k : o.offsets) {
        if (!(k > 0.0 && std::isfinite(k))) throw InputError(fmt::format("stability: --offset: {} must be > 0 sphere radii", k));
        try {
            validate_scene(moved_object(scene, o, k));
        } catch (const InputError&) {
            throw InputError(fmt::format("{}: stability: --offset: {} radii takes the eye or the sphere out of the environment "
                                         "of {} radii", scene.source, k, o.offset_distance));
        }
    }
    for (double g : o.gaps) {
        if (!(g > 0.0 && std::isfinite(g))) throw InputError(fmt::format("stability: --gap: {} must be > 0 sphere radii", g));
        validate_scene(with_neighbour(scene, g));  // a finite environment must hold the neighbour too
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

void write_failure_map(const std::string& dir, const ojson& row, double threshold, const std::string& path) {
    const Image a = read_image(dir + "/" + row["images"]["approx"].get<std::string>());
    const Image truth = read_image(dir + "/" + row["images"]["reference"].get<std::string>());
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

// Why a point fails (empty: it does not). finest_error: the error at the finest mesh of its method;
// baseline_error: its method's error at its growth axis's baseline (growth_axis).
std::vector<std::string> reasons(const ojson& row, const StabilityOptions& o, double finest_error, double baseline_error) {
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
    if (const GrowthAxis* g = growth_axis(row["params"]["axis"]); g && error - baseline_error > o.error_threshold)
        out.push_back(g->cause);
    return out;
}

}  // namespace

Scene nearby_environment_placement(Scene s, double radii) {
    const glm::dvec3 o = s.sphere().center, eye = orbited_eye(s.camera);
    const double r = s.sphere().radius, d = glm::length(eye - o), distance = radii * r;
    s.environment.distance = distance;
    s.environment.center = o;
    if (d < distance && r < distance) return s;
    // On the segment towards the eye at u = (d - r) / 2, both lie (d + r) / 2 from the centre.
    if ((d + r) / 2.0 >= distance)
        throw InputError(fmt::format("{}: stability: --distance: {} radii cannot hold both the eye ({} from the sphere's "
                                     "centre) and the sphere",
                                     s.source, radii, d));
    s.environment.center = o + (d - r) / 2.0 * (eye - o) / d;
    return s;
}

namespace {

// The camera's right: where a neighbour or a move stays in view.
glm::dvec3 camera_right(const Scene& s) {
    return glm::normalize(glm::cross(s.camera.target - orbited_eye(s.camera), s.camera.up));
}

// The glass and the camera moved together `radii` sphere radii to the camera's right, inside an
// environment of offset_distance radii placed about the unmoved glass: the image a cube map gives
// does not change, the world's does.
Scene moved_object(const Scene& base, const StabilityOptions& o, double radii) {
    Scene s = nearby_environment_placement(base, o.offset_distance);
    const glm::dvec3 shift = radii * s.sphere().radius * camera_right(s);
    s.sphere().center += shift;
    s.camera.eye += shift;
    s.camera.target += shift;
    return s;
}

// A chrome sphere of the glass's radius, `gap` radii from it, to the camera's right and 45 degrees
// behind it: in view beside the glass, reflected in it and seen through it.
Scene with_neighbour(const Scene& base, double gap) {
    Scene s = base;
    ObjectSettings chrome = s.objects.front();
    chrome.shape = ShapeKind::sphere;
    chrome.material = MaterialSettings{};
    chrome.material.kind = MaterialKind::mirror;
    chrome.material.ior_outside = s.material().ior_outside;
    const glm::dvec3 behind = glm::normalize(s.camera.target - orbited_eye(s.camera));
    chrome.sphere.center += (2.0 + gap) * s.sphere().radius * glm::normalize(camera_right(s) + behind);
    s.objects.push_back(chrome);
    s.objects_listed = true;
    return s;
}

// The glass as a shipped mesh at the sphere's place and size (both meshes are about 2 units
// across); the torus tilted 70 degrees about X so that the default camera sees through its hole.
Scene as_mesh(const Scene& base, const std::string& name, const std::string& out_dir) {
    Scene s = base;
    ObjectSettings& o = s.objects.front();
    o.shape = ShapeKind::mesh;
    o.mesh.file = fs::absolute(fs::path(out_dir) / "meshes" / (name + ".obj")).lexically_normal().string();
    o.mesh.transform.translate = o.sphere.center;
    o.mesh.transform.scale = glm::dvec3(o.sphere.radius);
    o.mesh.transform.rotate_deg = name == "torus" ? glm::dvec3(70.0, 0.0, 0.0) : glm::dvec3(0.0);
    s.objects_listed = true;
    return s;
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
        if (!options.distances.empty()) {
            Scene infinite = base;
            infinite.environment.distance = std::numeric_limits<double>::infinity();
            infinite.environment.center = glm::dvec3(0.0);
            add(m, "distance", "infinite", infinite);
        }
        for (double k : options.distances) add(m, "distance", k, nearby_environment_placement(base, k));
        if (!options.offsets.empty()) add(m, "offset", 0.0, moved_object(base, options, 0.0));
        for (double k : options.offsets) add(m, "offset", k, moved_object(base, options, k));
        if (!options.gaps.empty()) add(m, "neighbour", "none", base);
        for (double g : options.gaps) add(m, "neighbour", g, with_neighbour(base, g));
        if (options.shapes && shapes_apply(base, m)) {
            add(m, "shape", "sphere", base);
            for (const auto& [name, mesh] : shipped_meshes()) add(m, "shape", name, as_mesh(base, name, options.out_dir));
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
    const GrowthAxis* g = growth_axis(axis);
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
        write_failure_map(options.out_dir, row, options.error_threshold, options.out_dir + "/" + map);
        const double error = sweep_error(row);
        // The region says whose error it is: the subject's alone beside a neighbour (object.0).
        table.push_back({{"index", row["index"]}, {"method", method}, {"axis", axis}, {"value", row["params"][key]},
                         {"counts", row["counts"]}, {"error", std::isfinite(error) ? ojson(error) : ojson(nullptr)},
                         {"error_region", sweep_error_region(row)},
                         {"fails", reasons(row, options, finest[method], baseline_error(rows, method, axis))}, {"failure_map", map}});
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
