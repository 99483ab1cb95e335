#include <algorithm>
#include "glassbench/experiments/budget.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/experiments/charts.h"
#include "glassbench/core/error.h"
#include "glassbench/compare/heatmap.h"
#include "glassbench/core/image.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/validate.h"
#include "glassbench/compare/metrics.h"
#include "glassbench/experiments/sweep.h"
#include "glassbench/experiments/sweep_charts.h"
#include "sweep_detail.h"

namespace glassbench {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

struct Rung {
    const char* label;
    const char* adds;    // what the step adds over the rung before it
};

SweepPoint rung_point(std::size_t index, const std::string& label, Scene scene, const Scene& truth) {
    SweepPoint p;
    p.index = index;
    p.params = ojson{{"step", label}, {"raster.method", scene.raster.method}};
    p.scene = std::move(scene);
    p.truth = truth;
    return p;
}

// The reference's order layers as the budget names them (reference.h: order0 = R, order1 = TT, ...).
const std::pair<const char*, const char*> kOrders[] = {
    {"R", "order0"}, {"TT", "order1"}, {"TRT", "order2"}, {"3plus", "order3plus"}, {"total", ""}};

ojson write_order_images(const std::string& work_dir, const std::string& truth_rel, const std::string& out_dir) {
    const Image truth = read_image(work_dir + "/" + truth_rel);
    const Image total = truth.select({"R", "G", "B"});
    // One exposure for every layer, the total's, so their brightness compares directly.
    const double exposure = automatic_exposure(colour_planes(total, truth_rel));
    fs::create_directories(out_dir + "/orders");
    ojson files = ojson::object();
    for (const auto& [name, layer] : kOrders) {
        Image image = *layer ? truth.select({std::string(layer) + ".R", std::string(layer) + ".G", std::string(layer) + ".B"}) : total;
        image.channels = {"R", "G", "B"};
        const std::string rel = fmt::format("orders/{}.png", name);
        PngOptions png;
        png.exposure = static_cast<float>(exposure);
        write_png(out_dir + "/" + rel, image, png);
        files[name] = rel;
    }
    return files;
}

// What is left when every rung's physics is in: the best rung's error beyond the cube map's floor.
constexpr const char* kResidualCause = "beyond the cube map (best rung)";
// The rungs the fixes build on.
constexpr const char* kSeedRung = "seed fresnel (mesh)";
constexpr const char* kExactFresnelRung = "exact Fresnel";

// The directory under out_dir that holds the rungs' sweep.
constexpr const char* kRungsDir = "budget";

// A rung's reference and approximation, relative to out_dir (its row's images are relative to
// the rungs' directory), so the budget's page shows them without reading the rungs' results.json.
ojson rung_images(const ojson& row, const std::string& rungs_dir) {
    ojson images = ojson::object();
    for (const char* key : {"reference", "approx"}) images[key] = rungs_dir + "/" + row["images"][key].get<std::string>();
    return images;
}

std::string spectral_step(int n) { return fmt::format("three wavelengths -> spectrum ({} wavelengths)", n); }

std::string resampling_step(int face_size) { return fmt::format("environment resampling (face_size {})", face_size); }

double rung_error(const ojson& row) {
    const double e = sweep_error(row);
    if (!std::isfinite(e))
        throw InputError(fmt::format("budget: rung '{}' has no {}-region error (no sphere pixels?)",
                                     row["params"]["step"].get<std::string>(), sweep_error_region(row)));
    return e;
}

}  // namespace

std::vector<SweepPoint> budget_ladder(const Scene& scene, const BudgetOptions& options) {
    if (scene.material().kind != MaterialKind::glass)
        throw InputError(scene.source + ": material.kind: the budget needs glass (a mirror has no refraction to budget)");
    if (options.bounces < 1 || options.bounces > 16)
        throw InputError(fmt::format("budget: --bounces must be in [1, 16], got {}", options.bounces));
    sweep_detail::check_truth_spp(options.truth_spp, "budget: --truth-spp");
    if (options.size < 0 || options.size > 4096) throw InputError(fmt::format("budget: --size must be in [0, 4096], got {}", options.size));
    if (options.spectral < kSpectralRange.lo || options.spectral > kSpectralRange.hi)
        throw InputError(fmt::format("budget: --spectral must be in [{}, {}], got {}", kSpectralRange.lo, kSpectralRange.hi, options.spectral));
    Scene sized = scene;
    if (options.size > 0) sized.camera.width = sized.camera.height = options.size;
    Scene truth = sized;
    truth.reference.spp = options.truth_spp;
    truth.reference.geometry = GeometryMode::analytic;
    // Rungs before the dispersion step use one index for all channels: the middle (G) channel's.
    Scene mono = sized;
    if (mono.material().dispersion) mono.material().ior = mono.material().dispersion->y;
    mono.material().dispersion.reset();
    mono.raster.msaa = 1;
    const auto with = [](Scene s, const char* method, GeometryMode geometry, int bounces) {
        s.raster.method = method;
        s.raster.geometry = geometry;
        s.raster.bounces = bounces;
        return s;
    };
    std::vector<SweepPoint> ladder;
    const auto add = [&](const std::string& label, Scene s) {
        Scene t = truth;
        match_footprints(t, s);
        ladder.push_back(rung_point(ladder.size(), label, std::move(s), t));
    };
    // The first rung is the floor of every cube-map method: the truth itself reading the raster's
    // cube map, so its error is the environment's resampling and no method's.
    Scene cube_truth = truth;
    cube_truth.raster.method = reference_method();
    cube_truth.reference.sampling = PixelSampling::grid;
    cube_truth.reference.environment = EnvironmentLookup::cube;
    add(resampling_step(Environment::load(sized).face_size()), cube_truth);
    // The silhouette rung needs a sphere to draw analytically, the closed-form rungs (sphere-exact)
    // need every object to be one; on other scenes what they would remove stays in the residual.
    const auto spheres = std::count_if(scene.objects.begin(), scene.objects.end(),
                                       [](const ObjectSettings& o) { return o.shape == ShapeKind::sphere; });
    const bool closed_form = static_cast<std::size_t>(spheres) == scene.objects.size();
    add(kSeedRung, with(mono, "fresnel", GeometryMode::mesh, 0));
    if (spheres > 0) add("analytic silhouette", with(mono, "fresnel", GeometryMode::analytic, 0));
    add(kExactFresnelRung, with(mono, "fresnel-exact", GeometryMode::analytic, 0));
    if (closed_form) {
        add("second refraction", with(mono, "sphere-exact", GeometryMode::analytic, 0));
        add(fmt::format("internal bounces ({})", options.bounces), with(mono, "sphere-exact", GeometryMode::analytic, options.bounces));
    }
    if (closed_form && scene.material().dispersion) {
        Scene dispersed = sized;
        dispersed.raster.msaa = 1;
        Scene best = with(dispersed, "sphere-exact", GeometryMode::analytic, options.bounces);
        add("per-channel paths", best);
        // Three wavelengths -> spectrum: the best RGB-dispersion rung against the spectral truth, for a
        // glass with a formula. Its "removed" is negative: what the three-wavelength truth hid.
        if (scene.material().glass_holds() && options.spectral > 0) {
            Scene t = truth;
            t.reference.spectral = options.spectral;
            match_footprints(t, best);
            ladder.push_back(rung_point(ladder.size(), spectral_step(options.spectral), std::move(best), t));
        }
    }
    return ladder;
}

// The field's fixes and the user's shader are not rungs: each replaces one part of the rung it
// builds on, so its place in the budget is what it removes beyond that rung. parallax is
// fresnel-exact with the lookup corrected for a finite environment, two-sided fresnel-exact with
// an estimated second refraction, dynamic-cube fresnel-exact with each object's cube of the
// others, the user's shader (raster.shader) stands in for the seed's program. Each appears only on
// the scenes where it has something to fix.
std::vector<SweepPoint> budget_fixes(const Scene& scene, const std::vector<SweepPoint>& ladder) {
    const std::size_t first_index = ladder.size();
    const auto rung = [&](const std::string& label) -> const SweepPoint& {
        for (const SweepPoint& p : ladder)
            if (p.params["step"] == label) return p;
        throw Error(fmt::format("budget: no rung '{}'", label));
    };
    std::vector<SweepPoint> fixes;
    const auto add = [&](const std::string& label, const std::string& based_on, const std::string& method, bool parallax = false) {
        const SweepPoint& base = rung(based_on);
        SweepPoint p = base;
        p.index = first_index + fixes.size();
        p.scene.raster.method = method;
        p.scene.raster.parallax = parallax;
        p.params = ojson{{"step", label}, {"raster.method", method}, {"based_on", based_on}};
        if (parallax) p.params["raster.parallax"] = true;
        fixes.push_back(std::move(p));
    };
    if (scene.environment.finite()) {
        add("parallax-corrected lookup (parallax)", kExactFresnelRung, kParallaxMethod);
        // The same correction on the best closed-form rung against the ladder's own (RGB) truth: its
        // rays leave from the true exit points.
        const SweepPoint& last = ladder.back().truth.reference.spectral > 0 ? ladder[ladder.size() - 2] : ladder.back();
        const std::string& best = last.params["step"].get_ref<const std::string&>();
        if (last.scene.raster.method == "sphere-exact") add("parallax on the best rung (raster.parallax)", best, "sphere-exact", true);
    }
    // The exit refraction estimated in image space: any closed object, where sphere-exact needs spheres.
    add(fmt::format("estimated second refraction ({})", kTwoSidedMethod), kExactFresnelRung, kTwoSidedMethod);
    if (scene.objects.size() > 1) add(fmt::format("dynamic cube maps ({})", kDynamicCubeMethod), kExactFresnelRung, kDynamicCubeMethod);
    if (!scene.raster.shader.empty()) add("your shader (" + scene.raster.shader + ")", kSeedRung, kUserShaderMethod);
    return fixes;
}

BudgetShares budget_shares(const std::vector<double>& errors) {
    if (errors.size() < 2) throw InputError("budget: the ladder needs the resampling floor and the seed's rung");
    const double seed = errors[1];
    if (!(seed > 0)) throw InputError("budget: the seed rung's error must be > 0 to share it out");
    BudgetShares shares;
    shares.resampling = 100.0 * errors[0] / seed;
    for (std::size_t k = 2; k < errors.size(); ++k) shares.steps.push_back(100.0 * (errors[k - 1] - errors[k]) / seed);
    shares.residual = 100.0 * (errors.back() - errors[0]) / seed;
    return shares;
}

ojson run_budget(const Scene& scene, const BudgetOptions& options) {
    if (!fs::is_directory(options.out_dir)) throw OutputError(options.out_dir + ": output directory does not exist");
    std::vector<SweepPoint> points = budget_ladder(scene, options);
    const std::size_t rungs = points.size();
    for (SweepPoint& p : budget_fixes(scene, points)) points.push_back(std::move(p));
    EvaluationSettings settings;
    settings.raster_frames = options.raster_frames;
    settings.note = options.note;
    settings.progress = options.progress;
    // The rungs are a sweep of their own in out_dir/budget, so a sweep in out_dir keeps its points.
    const std::string work = options.out_dir + "/" + kRungsDir;
    CreatedDirectory work_dir(work);  // a first run that fails leaves no budget/points behind
    const ojson rows = evaluate_points(points, work, settings);
    std::vector<double> errors;
    for (std::size_t k = 0; k < rungs; ++k) errors.push_back(rung_error(rows[k]));
    const BudgetShares shares = budget_shares(errors);
    const auto step_row = [&](std::size_t k, ojson removed, ojson share) {
        return ojson{{"step", rows[k]["params"]["step"]}, {"method", rows[k]["method"]}, {"error", errors[k]},
                     {"removed", std::move(removed)}, {"share_percent", std::move(share)},
                     {"truth", rows[k]["truth"]}, {"images", rung_images(rows[k], kRungsDir)}};
    };
    ojson steps = ojson::array({step_row(0, nullptr, shares.resampling), step_row(1, nullptr, nullptr)});
    std::vector<Bar> bars{{rows[0]["params"]["step"].get<std::string>(), shares.resampling}};
    for (std::size_t k = 2; k < rungs; ++k) {
        steps.push_back(step_row(k, errors[k - 1] - errors[k], shares.steps[k - 2]));
        bars.push_back({rows[k]["params"]["step"].get<std::string>(), shares.steps[k - 2]});
    }
    bars.push_back({kResidualCause, shares.residual});
    ojson fixes = ojson::array();
    std::vector<Bar> fix_bars;
    for (std::size_t k = rungs; k < rows.size(); ++k) {
        const std::string based_on = rows[k]["params"]["based_on"];
        std::size_t base = 0;
        while (rows[base]["params"]["step"] != based_on) ++base;
        const double error = rung_error(rows[k]), removed = errors[base] - error, share = 100.0 * removed / errors[1];
        fixes.push_back(ojson{{"step", rows[k]["params"]["step"]}, {"method", rows[k]["method"]}, {"based_on", based_on},
                              {"error", error}, {"removed", removed}, {"share_percent", share},
                              {"truth", rows[k]["truth"]}, {"images", rung_images(rows[k], kRungsDir)}});
        fix_bars.push_back({rows[k]["params"]["step"].get<std::string>() + " vs " + based_on, share});
    }
    ojson budget{{"scene", scene.source},
                 {"metric", fmt::format("{0} region mean |error| of linear R, G, B (stats.{0}.abs.mean)", sweep_error_region(rows[0]))},
                 {"truth_spp", options.truth_spp},
                 {"total_error", errors[1]},
                 {"residual", {{"error", errors.back() - errors[0]}, {"share_percent", shares.residual},
                               {"cause", kResidualCause}}},
                 {"steps", steps},
                 {"fixes", fixes},
                 {"orders", write_order_images(work, rows[1]["images"]["reference"], options.out_dir)}};
    const ojson results{{"spec", {{"source", scene.source}, {"budget", true}}}, {"rows", rows}};
    write_text_file(work + "/results.json", results.dump(2) + "\n");
    CreatedDirectory charts_dir(options.out_dir + "/charts");
    write_bar_chart(error_budget_chart(bars), options.out_dir + "/charts/05_error_budget");
    if (!fix_bars.empty()) write_bar_chart(error_budget_fixes_chart(fix_bars), options.out_dir + "/charts/05_error_budget_fixes");
    write_text_file(options.out_dir + "/budget.json", budget.dump(2) + "\n");
    work_dir.keep();
    charts_dir.keep();
    return budget;
}

}  // namespace glassbench
