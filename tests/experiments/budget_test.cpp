// The error budget: the ladder's rungs, shares that add up to the whole, the files it writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "experiment_scenes.h"
#include "glassbench/experiments/budget.h"
#include "glassbench/experiments/html_report.h"
#include "glassbench/core/error.h"
#include "glassbench/scene/glass.h"
#include "run_binary.h"

using namespace glassbench;
namespace fs = std::filesystem;

namespace {

// A budget that renders in milliseconds per rung: 4-spp truth, 2 bounces, one timed frame.
BudgetOptions cheap_budget(const std::string& dir) {
    BudgetOptions options;
    options.out_dir = dir;
    options.truth_spp = 4;
    options.bounces = 2;
    options.raster_frames = 1;
    return options;
}

}  // namespace

TEST(BudgetShares, FloorStepsAndResidualSumToOneHundred) {
    // floor 0.004, seed 0.08, then steps; one makes it worse
    const std::vector<double> errors{0.004, 0.08, 0.05, 0.06, 0.02, 0.01};
    const auto shares = budget_shares(errors);
    ASSERT_EQ(shares.steps.size(), 4u);
    double sum = shares.resampling + shares.residual;
    for (double s : shares.steps) sum += s;
    EXPECT_NEAR(sum, 100.0, 1e-9);  // telescoping: exact up to rounding
    EXPECT_NEAR(shares.resampling, 5.0, 1e-9);
    EXPECT_NEAR(shares.steps[1], -12.5, 1e-9);
    EXPECT_NEAR(shares.residual, 7.5, 1e-9);  // (0.01 - 0.004) / 0.08
    EXPECT_THROW(budget_shares({0.0, 0.0}), InputError);
    EXPECT_THROW(budget_shares({0.01}), InputError);
}

TEST(BudgetLadder, AddsPerChannelPathsOnlyWithDispersion) {
    Scene scene = test::tiny_glass_scene();
    BudgetOptions options;
    const auto plain = budget_ladder(scene, options);
    ASSERT_EQ(plain.size(), 6u);
    // The first rung is the truth itself read through the raster's cube map (the resampling floor).
    EXPECT_EQ(plain[0].scene.raster.method, "reference");
    EXPECT_EQ(plain[0].scene.reference.environment, EnvironmentLookup::cube);
    EXPECT_EQ(plain[0].truth.reference.environment, EnvironmentLookup::source);
    EXPECT_EQ(plain[1].truth.reference.sampling, PixelSampling::grid);  // matched footprints
    EXPECT_EQ(plain[1].scene.raster.ssaa * plain[1].scene.raster.ssaa, plain[1].truth.reference.spp);
    EXPECT_EQ(plain[1].scene.raster.background, BackgroundRays::exact);  // the reference camera's directions
    EXPECT_EQ(plain[1].scene.raster.method, "fresnel");
    EXPECT_EQ(plain[1].scene.raster.geometry, GeometryMode::mesh);
    EXPECT_EQ(plain[5].scene.raster.bounces, options.bounces);
    scene.material().dispersion = glm::dvec3(1.51, 1.52, 1.53);
    const auto dispersed = budget_ladder(scene, options);
    ASSERT_EQ(dispersed.size(), 7u);
    EXPECT_FALSE(dispersed[5].scene.material().dispersion.has_value());
    EXPECT_DOUBLE_EQ(dispersed[5].scene.material().ior, 1.52);  // the middle channel's index
    EXPECT_TRUE(dispersed[6].scene.material().dispersion.has_value());
    EXPECT_TRUE(dispersed[1].truth.material().dispersion.has_value());  // the truth keeps dispersion
}

// A glass with a formula adds the rung "three wavelengths -> spectrum": the per-channel rung's scene
// against the spectral truth at options.spectral wavelengths; channel indices alone, or
// --spectral 0, leave it out.
TEST(BudgetLadder, AddsTheSpectralRungOnlyForAGlassWithAFormula) {
    Scene scene = test::tiny_glass_scene();
    scene.material().dispersion = glm::dvec3(1.51, 1.52, 1.53);
    BudgetOptions options;
    EXPECT_EQ(budget_ladder(scene, options).size(), 7u);
    const GlassFormula& f = find_glass("N-SF11").formula;
    scene.material().glass = "N-SF11";
    scene.material().formula = f;
    scene.material().ior = glass_index(f, kLineDNm);
    scene.material().dispersion = glm::dvec3(glass_index(f, 700.0), glass_index(f, 546.1), glass_index(f, 435.8));
    const auto ladder = budget_ladder(scene, options);
    ASSERT_EQ(ladder.size(), 8u);
    EXPECT_EQ(ladder[7].truth.reference.spectral, options.spectral);
    EXPECT_EQ(ladder[6].truth.reference.spectral, 0);
    EXPECT_EQ(ladder[7].scene.raster.method, ladder[6].scene.raster.method);
    EXPECT_EQ(ladder[7].truth.reference.spp, ladder[6].truth.reference.spp);
    options.spectral = 0;
    EXPECT_EQ(budget_ladder(scene, options).size(), 7u);
    options.spectral = 65;
    EXPECT_THROW(budget_ladder(scene, options), InputError);
}

// N-SF11 at 48 px: the three-index raster is farther from the spectrum than from the three-
// wavelength truth (the spectrum smears what three wavelengths draw as three copies), so the
// rung's "removed" is negative (measured at 64 px on the courtyard: -1.85 % of the seed's error).
TEST(RunBudget, SpectralRungShowsWhatThreeWavelengthsHide) {
    Scene scene = test::tiny_glass_scene(48);
    const GlassFormula& f = find_glass("N-SF11").formula;
    scene.material().glass = "N-SF11";
    scene.material().formula = f;
    scene.material().ior = glass_index(f, kLineDNm);
    scene.material().dispersion = glm::dvec3(glass_index(f, 700.0), glass_index(f, 546.1), glass_index(f, 435.8));
    const std::string dir = test::make_temp_dir("budget_spectral");
    BudgetOptions options = cheap_budget(dir);
    options.spectral = 16;
    const auto budget = run_budget(scene, options);
    ASSERT_EQ(budget["steps"].size(), 8u);
    EXPECT_LT(budget["steps"][7]["removed"].get<double>(), 0.0);
    EXPECT_GT(budget["steps"][7]["error"].get<double>(), budget["steps"][6]["error"].get<double>());
    // Each step names its truth and its images, and the budget's page shows the spectral one as such.
    EXPECT_EQ(budget["steps"][7]["truth"]["spectral"], 16);
    EXPECT_EQ(budget["steps"][6]["truth"]["spectral"], 0);
    for (const auto& step : budget["steps"])
        for (const char* key : {"reference", "approx"}) EXPECT_TRUE(fs::is_regular_file(dir + "/" + step["images"][key].get<std::string>())) << step;
    const std::string html = build_report(dir);
    EXPECT_NE(html.find("<figcaption>spectral reference, 16 wavelengths</figcaption>"), std::string::npos);
    fs::remove_all(dir);
}

// A scene with a mesh keeps the rungs every object can take: no analytic silhouette without a
// sphere, no closed-form sphere-exact rungs unless every object is a sphere.
TEST(BudgetLadder, LeavesOutTheRungsAMeshCannotTake) {
    Scene scene = test::tiny_glass_scene();
    scene.objects.front().shape = ShapeKind::mesh;
    scene.objects.front().mesh.file = "torus.obj";
    scene.objects_listed = true;
    const auto mesh_only = budget_ladder(scene, {});
    ASSERT_EQ(mesh_only.size(), 3u);
    EXPECT_EQ(mesh_only[0].scene.raster.method, "reference");
    EXPECT_EQ(mesh_only[1].scene.raster.method, "fresnel");
    EXPECT_EQ(mesh_only[2].scene.raster.method, "fresnel-exact");
    ObjectSettings ball;
    ball.sphere.center = glm::dvec3(3.0, 0.0, 0.0);
    scene.objects.push_back(ball);
    const auto mixed = budget_ladder(scene, {});
    ASSERT_EQ(mixed.size(), 4u);  // the silhouette rung is back for the sphere
    for (const auto& rung : mixed) EXPECT_NE(rung.scene.raster.method, "sphere-exact");
}

TEST(BudgetLadder, RefusesAMirrorBadBouncesAndBadSizes) {
    Scene mirror = test::tiny_glass_scene();
    mirror.material().kind = MaterialKind::mirror;
    EXPECT_THROW(budget_ladder(mirror, {}), InputError);
    BudgetOptions options;
    options.bounces = 0;
    EXPECT_THROW(budget_ladder(test::tiny_glass_scene(), options), InputError);
    options.bounces = 2;
    options.size = -1;
    EXPECT_THROW(budget_ladder(test::tiny_glass_scene(), options), InputError);
    options.size = 20;
    EXPECT_EQ(budget_ladder(test::tiny_glass_scene(), options)[0].truth.camera.width, 20);  // --size sets truth and rungs
}

TEST(RunBudget, SharesSumToTheWholeAndFilesAreWritten) {
    const std::string dir = test::make_temp_dir("budget");
    const auto budget = run_budget(test::tiny_glass_scene(), cheap_budget(dir));
    double sum = budget["residual"]["share_percent"].get<double>();
    for (const auto& step : budget["steps"])
        if (!step["share_percent"].is_null()) sum += step["share_percent"].get<double>();
    EXPECT_NEAR(sum, 100.0, 1e-9);
    EXPECT_GT(budget["total_error"].get<double>(), 0.0);
    // The exact sphere with bounces must beat the seed's program: the ladder's point.
    EXPECT_LT(budget["residual"]["error"].get<double>(), budget["total_error"].get<double>());
    // The report reads the floor first: the resampling rung heads the steps with its share.
    EXPECT_EQ(budget["steps"][0]["method"], "reference");
    EXPECT_GT(budget["steps"][0]["share_percent"].get<double>(), 0.0);
    EXPECT_TRUE(budget["steps"][1]["share_percent"].is_null());  // the seed: the whole
    for (const char* f : {"budget.json", "charts/05_error_budget.svg", "orders/R.png", "orders/TT.png", "orders/TRT.png",
                          "orders/3plus.png", "budget/results.json"})
        EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;
    fs::remove_all(dir);
}

namespace {

// The budget of a 48-pixel glass sphere with the given per-channel indices, rendered for real
// (Embree reference at 4 spp, OSMesa raster).
nlohmann::ordered_json dispersion_budget(const glm::dvec3& channel_ior) {
    Scene scene = test::tiny_glass_scene(48);
    scene.material().ior = channel_ior.y;
    scene.material().dispersion = channel_ior;
    const std::string dir = test::make_temp_dir("budget_dispersion");
    auto budget = run_budget(scene, cheap_budget(dir));
    fs::remove_all(dir);
    return budget;
}

}  // namespace

// Dense flint's spread (n_F - n_C about 0.03) over three channels: the reference splits the colours,
// so tracing each channel with its own index must remove error the single-index rung leaves
// (measured: 2.5 % of the seed's error at this size).
TEST(RunBudget, PerChannelStepRemovesErrorForADispersiveSphere) {
    const auto budget = dispersion_budget({1.60, 1.62, 1.64});
    ASSERT_EQ(budget["steps"].size(), 7u);
    const auto& step = budget["steps"][6];
    EXPECT_EQ(step["step"], "per-channel paths");
    EXPECT_GT(step["share_percent"].get<double>(), 0.0);
}

// Equal indices: the per-channel program traces the single-index path three times, so the rung's
// image and error are the previous rung's exactly (the raster is deterministic) and its share is 0.
TEST(RunBudget, PerChannelStepIsExactlyZeroWithoutDispersion) {
    const auto budget = dispersion_budget({1.52, 1.52, 1.52});
    ASSERT_EQ(budget["steps"].size(), 7u);
    EXPECT_EQ(budget["steps"][6]["error"].get<double>(), budget["steps"][5]["error"].get<double>());
    EXPECT_EQ(budget["steps"][6]["share_percent"].get<double>(), 0.0);
}

namespace {

// The tiny glass sphere under a nearby environment (radius 6 about the origin) with a chrome sphere
// beside it and the docs' user shader (the seed's fresnel written as one): every fix has something
// to fix.
Scene scene_for_every_fix() {
    Scene scene = test::tiny_glass_scene();
    scene.environment.distance = 6.0;
    ObjectSettings chrome;
    chrome.sphere.center = glm::dvec3(1.6, 0.0, 0.0);
    chrome.sphere.radius = 0.5;
    chrome.material.kind = MaterialKind::mirror;
    scene.objects.push_back(chrome);
    scene.objects_listed = true;
    scene.raster.shader = GLASSBENCH_SOURCE_DIR "/assets/shaders/fresnel.glsl";
    return scene;
}

}  // namespace

// Each fix is the rung it builds on with its method swapped in, and appears only where it has
// something to fix: parallax on a finite environment, two-sided on any scene, dynamic-cube on
// several objects, the user's shader when the scene names one.
TEST(BudgetFixes, EachFixIsItsBaseRungWithItsMethod) {
    const Scene scene = scene_for_every_fix();
    const auto ladder = budget_ladder(scene, {});
    const auto fixes = budget_fixes(scene, ladder);
    ASSERT_EQ(fixes.size(), 5u);
    const std::string best = ladder.back().params["step"];  // the internal bounces, every object a sphere
    const std::vector<std::pair<std::string, std::string>> expected{{"parallax", "exact Fresnel"},
                                                                    {"sphere-exact", best},
                                                                    {"two-sided", "exact Fresnel"},
                                                                    {"dynamic-cube", "exact Fresnel"},
                                                                    {"shader", "seed fresnel (mesh)"}};
    for (std::size_t k = 0; k < fixes.size(); ++k) {
        EXPECT_EQ(fixes[k].index, ladder.size() + k);
        EXPECT_EQ(fixes[k].scene.raster.method, expected[k].first);
        EXPECT_EQ(fixes[k].params["based_on"], expected[k].second);
        const auto base = std::find_if(ladder.begin(), ladder.end(), [&](const SweepPoint& p) { return p.params["step"] == expected[k].second; });
        ASSERT_NE(base, ladder.end());
        EXPECT_EQ(fixes[k].scene.raster.geometry, base->scene.raster.geometry);  // only the method changes
        EXPECT_EQ(fixes[k].truth.reference.spp, base->truth.reference.spp);
        EXPECT_EQ(fixes[k].scene.raster.parallax, k == 1);  // the best rung with its lookups corrected
    }
    // One sphere under a distant sky, no shader: only the estimated exit refraction applies.
    const auto plain = budget_fixes(test::tiny_glass_scene(), budget_ladder(test::tiny_glass_scene(), {}));
    ASSERT_EQ(plain.size(), 1u);
    EXPECT_EQ(plain[0].scene.raster.method, "two-sided");
}

// Rendered for real at 32²: the seed's fresnel as a user shader renders bit for bit like the
// built-in (docs/raster.md), so its error is the seed rung's exactly and it removes nothing; the
// best rung with parallax-corrected lookups follows the truth's own paths (tests/integration's
// parallax_test), so it removes error the direction-only rung keeps; the others are evaluated and
// charted.
TEST(RunBudget, FixesAreEvaluatedBesideTheLadder) {
    const std::string dir = test::make_temp_dir("budget_fixes");
    const auto budget = run_budget(scene_for_every_fix(), cheap_budget(dir));
    ASSERT_EQ(budget["fixes"].size(), 5u);
    EXPECT_GT(budget["fixes"][1]["removed"].get<double>(), 0.0);
    const auto& shader = budget["fixes"][4];
    EXPECT_EQ(shader["method"], "shader");
    EXPECT_EQ(shader["error"].get<double>(), budget["steps"][1]["error"].get<double>());
    EXPECT_EQ(shader["removed"].get<double>(), 0.0);
    for (const auto& fix : budget["fixes"]) EXPECT_TRUE(std::isfinite(fix["error"].get<double>())) << fix["step"];
    EXPECT_TRUE(fs::exists(fs::path(dir) / "charts/05_error_budget_fixes.svg"));
    fs::remove_all(dir);
}
