#include "glassbench/experiments/sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <memory>

#include <fmt/format.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/clock.h"
#include "glassbench/compare/comparison.h"
#include "glassbench/scene/environment.h"
#include "glassbench/core/error.h"
#include "glassbench/compare/heatmap.h"
#include "glassbench/compare/report.h"
#include "glassbench/core/json_file.h"
#include "glassbench/raster/raster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/scene_file.h"
#include "glassbench/scene/validate.h"
#include "glassbench/experiments/sweep_charts.h"
#include "sweep_detail.h"

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace glassbench {

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

namespace sweep_detail {

RenderAssets AssetCache::get(const Scene& scene) {
    const nlohmann::json file = scene_to_json(scene);
    const std::string base_dir = fs::absolute(scene.base_dir).lexically_normal().string();
    nlohmann::json key = file["environment"];
    key.erase("distance");  // where the environment is painted does not change its texels
    key.erase("center");
    key["base_dir"] = base_dir;
    auto& env = m_envs[key.dump()];
    if (!env) {
        env = std::make_unique<Environment>(Environment::load(scene));
        if (m_note)
            for (const EnvironmentNote& n : environment_notes(scene, *env)) m_note(n.file, n.message);
    }
    const std::vector<TriangleMesh>* placed = meshes(scene, file, base_dir);
    const UserShader* shader = user_shader(scene);
    if (!scene.material().normal_map.enabled()) return {*env, nullptr, placed, shader};
    // The map's texels depend on its source only (the strength scales them in the shading).
    const NormalMapSettings& n = scene.material().normal_map;
    auto& map = m_normal_maps[nlohmann::json{{"name", n.builtin}, {"image", n.image}, {"base_dir", base_dir}}.dump()];
    if (!map) map = std::make_unique<NormalMap>(*load_normal_map(scene));
    return {*env, map.get(), placed, shader};
}

// A shader file is read once per resolved path, however many points (or axis values) name it.
const UserShader* AssetCache::user_shader(const Scene& scene) {
    if (scene.raster.shader.empty()) return nullptr;
    auto& shader = m_user_shaders[fs::absolute(resolve_path(scene, scene.raster.shader)).lexically_normal().string()];
    if (!shader) shader = std::make_unique<UserShader>(*load_user_shader(scene));
    return shader.get();
}

// The placed meshes depend on the objects' shapes and placements, and their checks on the camera
// and the environment's sphere, not on the materials.
const std::vector<TriangleMesh>* AssetCache::meshes(const Scene& scene, const nlohmann::json& file, const std::string& base_dir) {
    if (!has_mesh_objects(scene)) return nullptr;
    nlohmann::json key = {{"objects", file["objects"]}, {"camera", file["camera"]}, {"environment", file["environment"]},
                          {"base_dir", base_dir}};
    for (auto& o : key["objects"]) o.erase("material");
    auto& placed = m_meshes[key.dump()];
    if (!placed) placed = std::make_unique<std::vector<TriangleMesh>>(SceneAssets::load_meshes(scene));
    return placed.get();
}

void build_sampled_cube(const Scene& scene, bool raster, const RenderAssets& assets, const std::function<CubeProgress()>& progress) {
    if (!raster && scene.reference.environment != EnvironmentLookup::cube) return;
    assets.environment.cube(progress ? progress() : CubeProgress{});
}

// The ground truth of a point, rendered once per cache key and kept in out_dir/ref/<key>.exr with
// its render time beside it, so later points, later runs and other shards reuse it.
Rendered truth_image(const Scene& truth, const RenderAssets& assets, const std::string& out_dir, std::string& rel_path,
                     const std::function<CubeProgress()>& cube_progress) {
    const std::string key = reference_cache_key(truth);
    rel_path = "ref/" + key + ".exr";
    const std::string image_path = out_dir + "/" + rel_path, meta_path = out_dir + "/ref/" + key + ".json";
    Rendered r;
    if (fs::exists(image_path) && fs::exists(meta_path)) {
        r.image = read_image(image_path);
        r.ms = read_json_file(meta_path).at("render_ms").get<double>();
        return r;
    }
    build_sampled_cube(truth, false, assets, cube_progress);
    const ReferenceImage ref = ReferenceRenderer(truth, assets).render();
    r.image = ref.image;
    r.ms = ref.stats.render_seconds * 1e3;
    write_exr(image_path, r.image);
    write_text_file(meta_path, ojson{{"render_ms", r.ms}, {"rays", ref.stats.rays}, {"spp", truth.reference.spp}}.dump(2) + "\n");
    return r;
}

Rendered approximation(const Scene& scene, const RenderAssets& assets, int frames, const std::function<CubeProgress()>& cube_progress) {
    Rendered r;
    const bool rasterised = scene.raster.method != reference_method();
    build_sampled_cube(scene, rasterised, assets, cube_progress);
    if (!rasterised) {
        const ReferenceImage ref = ReferenceRenderer(scene, assets).render();
        r.image = ref.image;
        r.ms = r.first_ms = ref.stats.render_seconds * 1e3;
        return r;
    }
    RasterRenderer raster(scene, assets);
    auto t0 = std::chrono::steady_clock::now();
    r.image = raster.render();
    r.first_ms = seconds_since(t0) * 1e3;
    std::vector<double> times;
    for (int k = 0; k < frames; ++k) {
        t0 = std::chrono::steady_clock::now();
        r.image = raster.render();
        times.push_back(seconds_since(t0) * 1e3);
    }
    r.ms = median(times);
    return r;
}

ojson counts_json(const Image& image) {
    std::size_t nan = 0, inf = 0;
    for (int c = 0; c < 3 && c < image.num_channels(); ++c)
        for (std::size_t p = 0; p < static_cast<std::size_t>(image.width) * image.height; ++p) {
            const float v = image.pixels[p * image.num_channels() + c];
            nan += std::isnan(v) ? 1 : 0;
            inf += std::isinf(v) ? 1 : 0;
        }
    ojson j{{"nan", nan}, {"inf", inf}};
    if (image.channel_index("undefined") >= 0) {
        const RasterStats s = raster_stats(image);
        j["undefined"] = s.undefined_pixels;
        j["tir"] = s.tir_pixels;
        j["fresnel_clamped"] = s.fresnel_clamped_pixels;
    } else {
        j["undefined"] = 0;
    }
    return j;
}


Comparison compare_to_truth(const Image& truth, const Image& approx, const std::string& truth_path,
                            const std::string& approx_path, const std::vector<double>& thresholds) {
    // Both renderers write colour and coverage; the rest of their channels differ by design. The
    // truth's object_id comes along: on a scene of several objects it gives each its region.
    const std::vector<std::string> compared{"R", "G", "B", "coverage"};
    std::vector<std::string> truth_channels = compared;
    if (truth.channel_index("object_id") >= 0) truth_channels.push_back("object_id");
    const Image truth_rgb = truth.select(truth_channels), approx_rgb = approx.select(compared);
    const InputInfo ref_info{truth_path, truth_rgb.width, truth_rgb.height, truth_channels, true};
    const InputInfo test_info{approx_path, approx_rgb.width, approx_rgb.height, compared, true};
    CompareOptions options;
    options.stats.thresholds = thresholds;
    options.nonfinite = NonFinite::exclude;  // counted in "counts"; the statistics cover the rest
    return compare_images(truth_rgb, approx_rgb, ref_info, test_info, options);
}

void check_truth_spp(int spp, const std::string& option) {
    if (spp_side(spp) == 0)
        throw InputError(fmt::format("{}: must be a perfect square n*n in [{}, {}], got {}", option, kSppRange.lo, kSppRange.hi, spp));
}

}  // namespace sweep_detail

void match_footprints(Scene& truth, Scene& approx) {
    const int n = spp_side(truth.reference.spp);
    truth.reference.sampling = PixelSampling::grid;
    if (approx.raster.method == reference_method() || n < 1) return;
    approx.raster.background = BackgroundRays::exact;
    if (static_cast<long long>(std::max(approx.camera.width, approx.camera.height)) * n <= kImageSideRange.hi)
        approx.raster.ssaa = n;
}

namespace {

using namespace sweep_detail;

ojson number_json(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

ojson stats_json(const Comparison& c, const std::vector<double>& thresholds) {
    ojson all = ojson::object();
    for (const RegionStats& rs : c.stats) {
        const auto q = [&](const std::string& name) { return number_json(c.quantity(rs.region, name)); };
        ojson over = ojson::object();
        const MapStats& abs_stats = rs.maps[map_index("abs")];
        for (std::size_t k = 0; k < thresholds.size() && k < abs_stats.fraction_over.size(); ++k)
            over[fmt::format("{}", thresholds[k])] = abs_stats.fraction_over[k];
        all[rs.region] = ojson{
            {"pixels", rs.pixels},
            {"psnr", q("psnr")},
            {"rmse", q("rmse")},
            {"abs", {{"mean", q("abs.mean")}, {"p95", q("abs.p95")}, {"p99", q("abs.p99")}, {"max", q("abs.max")},
                     {"fraction_over", over}}},
            {"flip", {{"mean", q("flip.mean")}, {"weighted_median", q("flip.weighted_median")}, {"p95", q("flip.p95")}}},
            {"ssim", {{"mean", q("ssim.mean")}}},
        };
    }
    return all;
}

// What the charts need and the params may not say: the relative index and the mesh size.
ojson scene_summary(const Scene& scene) {
    const bool mesh = scene.raster.geometry == GeometryMode::mesh;
    // uv_sphere_mesh: two triangles per quad except one at each pole, segments x (2 rings - 2).
    const long long triangles = 2LL * scene.sphere().segments * (scene.sphere().rings - 1);
    return ojson{{"ior", scene.material().ior}, {"ior_outside", scene.material().ior_outside},
                 {"geometry", mesh ? "mesh" : "analytic"}, {"triangles", mesh ? ojson(triangles) : ojson(nullptr)}};
}

// The GL device the raster points are timed on, asked once per process (a fresh OSMesa context).
const std::string& raster_device() {
    static const std::string device = opengl_version();
    return device;
}

ojson run_point(const EvaluationSettings& settings, const SweepPoint& p, const std::string& out_dir, AssetCache& assets_cache) {
    const RenderAssets assets = assets_cache.get(p.scene);
    std::string truth_rel;
    const Rendered truth = truth_image(p.truth, assets_cache.get(p.truth), out_dir, truth_rel, settings.progress.environment);
    const Rendered approx = approximation(p.scene, assets, settings.raster_frames, settings.progress.environment);
    const std::string dir_rel = fmt::format("points/{:05}", p.index);
    fs::create_directories(out_dir + "/" + dir_rel);
    write_exr(out_dir + "/" + dir_rel + "/approx.exr", approx.image);

    const Comparison cmp = compare_to_truth(truth.image, approx.image, out_dir + "/" + truth_rel,
                                            out_dir + "/" + dir_rel + "/approx.exr", settings.thresholds);
    // FLIP is the heatmap users look at: perceptual, in [0, 1], comparable across points.
    HeatmapOptions heat_options;
    label_heatmap(heat_options, "flip", cmp.hdr);
    const auto& flip = cmp.maps.get("flip").values;
    const HeatRange range = heatmap_range(flip, cmp.valid, "flip", heat_options);
    const Image heat = render_heatmap(flip, cmp.maps.width, cmp.maps.height, cmp.valid, range, heat_options);
    write_png(out_dir + "/" + dir_rel + "/heatmap.png", heat);
    write_png(out_dir + "/" + dir_rel + "/sheet.png",
              render_sheet(cmp.reference_colour, cmp.test_colour, heat, automatic_exposure(cmp.reference_colour), heat_options,
                           ToneMap::clip, sheet_panel_label("reference", truth_rel, {{"renderer", reference_method()}}),
                           sheet_panel_label("test", dir_rel + "/approx.exr", {{"method", p.scene.raster.method}}, p.index)));

    return ojson{
        {"index", p.index},
        {"params", p.params},
        {"method", p.scene.raster.method},
        {"scene", scene_summary(p.scene)},
        {"timings", {{"raster_ms", p.scene.raster.method == reference_method() ? ojson(nullptr) : ojson(approx.ms)},
                     {"raster_first_frame_ms", p.scene.raster.method == reference_method() ? ojson(nullptr) : ojson(approx.first_ms)},
                     {"approx_ms", approx.ms},
                     {"reference_ms", truth.ms}}},
        {"counts", counts_json(approx.image)},
        {"stats", stats_json(cmp, settings.thresholds)},
        {"images", {{"reference", truth_rel}, {"approx", dir_rel + "/approx.exr"}, {"heatmap", dir_rel + "/heatmap.png"},
                    {"sheet", dir_rel + "/sheet.png"}}},
        // What the reference image is, for the pages that show it (the report's caption).
        {"truth", {{"spp", p.truth.reference.spp}, {"spectral", p.truth.reference.spectral}}},
        {"device", {{"raster", p.scene.raster.method == reference_method() ? ojson(nullptr) : ojson(raster_device())}}},
        {"heatmap_legend", heatmap_legend_json(range, heat_options, cmp.valid, cmp.maps.width, cmp.maps.height)},
    };
}

ojson spec_json(const SweepSpec& spec) {
    ojson axes = ojson::array();
    for (const auto& a : spec.axes)
        axes.push_back(a.variants ? ojson{{"variants", a.values}} : ojson{{"path", a.path}, {"values", a.values}});
    ojson j{{"source", spec.source}, {"hash", hex64(spec.hash)}, {"axes", axes}, {"raster_frames", spec.raster_frames},
            {"thresholds", spec.thresholds}, {"truth", spec.truth}};
    if (!spec.skipped.empty()) {
        j["skipped"] = ojson::array();
        for (const SkippedPoint& p : spec.skipped) j["skipped"].push_back({{"index", p.index}, {"params", p.params}, {"why", p.why}});
    }
    return j;
}

void write_results(const ojson& results, const std::string& out_dir, const std::string& stem) {
    write_text_file(out_dir + "/" + stem + ".json", results.dump(2) + "\n");
    write_text_file(out_dir + "/" + stem + ".csv", results_csv(results));
}

}  // namespace

ojson evaluate_points(const std::vector<SweepPoint>& points, const std::string& out_dir, const EvaluationSettings& settings) {
    fs::create_directories(out_dir + "/ref");
    AssetCache assets(settings.note);
    ojson rows = ojson::array();
    for (std::size_t k = 0; k < points.size(); ++k) {
        rows.push_back(run_point(settings, points[k], out_dir, assets));
        if (settings.progress.points) settings.progress.points(k + 1, points.size(), points[k].params.dump());
    }
    return rows;
}

ojson run_sweep(const SweepSpec& spec, const SweepOptions& options) {
    if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
        throw InputError(fmt::format("--shard: need 0 <= i < N, got {}/{}", options.shard, options.shards));
    if (!fs::is_directory(options.out_dir)) throw OutputError(options.out_dir + ": output directory does not exist");
    const auto points = shard_points(sweep_points(spec), options.shard, options.shards);
    for (const auto& p : points)
        if (p.scene.raster.method != reference_method())
            check_raster_method(p.scene.raster.method, p.scene, fmt::format("{}: point {}: raster.method", spec.source, p.index));
    const ojson rows = evaluate_points(points, options.out_dir, {spec.raster_frames, spec.thresholds, options.note, options.progress});
    ojson results{{"spec", spec_json(spec)}, {"shard", {{"index", options.shard}, {"count", options.shards}}}, {"rows", rows}};
    const std::string stem = options.shards == 1 ? "results" : fmt::format("results.shard-{}-of-{}", options.shard, options.shards);
    write_results(results, options.out_dir, stem);
    if (options.shards == 1) write_sweep_charts(results, options.out_dir);  // a shard alone would chart part of the sweep
    return results;
}

ojson merge_sweep_results(const std::vector<std::string>& files, const std::string& out_dir) {
    if (files.empty()) throw InputError("sweep --merge: no shard files given");
    ojson merged;
    std::map<std::size_t, ojson> rows;
    for (const auto& file : files) {
        const ojson shard = ojson::parse(read_json_file(file).dump());
        if (!shard.contains("spec") || !shard.contains("rows")) throw InputError(file + ": not a sweep results file");
        if (merged.is_null()) merged = ojson{{"spec", shard["spec"]}};
        else if (shard["spec"]["hash"] != merged["spec"]["hash"])
            throw InputError(file + ": belongs to a different sweep (spec hash differs)");
        for (const auto& row : shard["rows"]) {
            const auto index = row.at("index").get<std::size_t>();
            if (!rows.emplace(index, row).second) throw InputError(fmt::format("{}: point {} appears twice", file, index));
        }
    }
    std::size_t expected = 1;
    for (const auto& axis : merged["spec"]["axes"]) expected *= axis.contains("variants") ? axis["variants"].size() : axis["values"].size();
    std::set<std::size_t> skipped;
    for (const auto& p : merged["spec"].value("skipped", ojson::array())) skipped.insert(p.at("index").get<std::size_t>());
    for (std::size_t k = 0; k < expected; ++k)
        if (!rows.count(k) && !skipped.count(k)) throw InputError(fmt::format("sweep --merge: point {} is missing from every shard", k));
    merged["rows"] = ojson::array();
    for (auto& [index, row] : rows) merged["rows"].push_back(row);
    write_results(merged, out_dir, "results");
    write_sweep_charts(merged, out_dir);
    return merged;
}

std::string results_csv(const ojson& results) {
    std::vector<std::string> axes;  // every parameter any row sets, in first-seen order
    for (const auto& row : results["rows"])
        for (const auto& item : row["params"].items())
            if (std::find(axes.begin(), axes.end(), item.key()) == axes.end()) axes.push_back(item.key());
    std::string out = "index";
    for (const auto& a : axes) out += "," + a;
    out += ",method,raster_ms,raster_first_frame_ms,approx_ms,reference_ms,nan,inf,undefined,region,pixels,"
           "abs_mean,abs_p95,abs_p99,abs_max,rmse,psnr,flip_mean,flip_weighted_median,ssim_mean\n";
    // A member that may be absent (a parameter another row's axis sets, a timing only raster rows
    // have) is an empty cell: const operator[] on a missing key would be undefined behaviour.
    const auto cell = [](const ojson& object, std::initializer_list<const char*> path) {
        const ojson* v = &object;
        for (const char* key : path) {
            if (!v->is_object() || !v->contains(key)) return std::string();
            v = &(*v)[key];
        }
        return v->is_null() ? std::string() : v->is_string() ? v->get<std::string>() : v->dump();
    };
    for (const auto& row : results["rows"]) {
        for (const auto& [region, s] : row["stats"].items()) {
            out += cell(row, {"index"});
            for (const auto& a : axes) out += "," + cell(row["params"], {a.c_str()});
            const auto& t = row.value("timings", ojson::object());
            const auto& c = row.value("counts", ojson::object());
            out += fmt::format(",{},{},{},{},{},{},{},{},{},{}", cell(row, {"method"}), cell(t, {"raster_ms"}),
                               cell(t, {"raster_first_frame_ms"}), cell(t, {"approx_ms"}), cell(t, {"reference_ms"}),
                               cell(c, {"nan"}), cell(c, {"inf"}), cell(c, {"undefined"}), region, cell(s, {"pixels"}));
            out += fmt::format(",{},{},{},{},{},{},{},{},{}\n", cell(s, {"abs", "mean"}), cell(s, {"abs", "p95"}),
                               cell(s, {"abs", "p99"}), cell(s, {"abs", "max"}), cell(s, {"rmse"}), cell(s, {"psnr"}),
                               cell(s, {"flip", "mean"}), cell(s, {"flip", "weighted_median"}), cell(s, {"ssim", "mean"}));
        }
    }
    return out;
}

}  // namespace glassbench
