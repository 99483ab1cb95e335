// The Fresnel fit: Schlick's parameters, recovery of known parameters on a synthetic target
// (the raster's own frame), and a fit that never loses to the seed's defaults or Schlick.
#include <gtest/gtest.h>

#include <filesystem>

#include "experiment_scenes.h"
#include "glassbench/core/error.h"
#include "glassbench/experiments/fit.h"
#include "glassbench/raster/raster.h"
#include "run_binary.h"

using namespace glassbench;
namespace fs = std::filesystem;

TEST(Schlick, NormalIncidenceReflectanceOfCrownGlass) {
    const FresnelApprox s = schlick_fresnel(1.5, 1.0);
    EXPECT_NEAR(s.bias, 0.04, 1e-12);  // ((1 - 1.5) / (1 + 1.5))^2
    EXPECT_NEAR(s.scale, 0.96, 1e-12);
    EXPECT_EQ(s.power, 5.0);
}

TEST(FitFresnel, RecoversKnownParametersOnASyntheticTarget) {
    Scene scene = test::tiny_glass_scene(48);
    scene.raster.method = "fresnel";
    scene.raster.geometry = GeometryMode::analytic;
    const Environment env = Environment::load(scene);
    Scene truth = scene;
    truth.material().fresnel_approx = {0.1, 0.6, 2.5};  // inside [0, 1] over the sphere: no clamping
    const Image target = render_raster(truth, env);
    const FresnelFit fit = fit_fresnel_approx(scene, env, target, FresnelApprox{}, 300);
    // The target is the renderer's own output, so the optimum's error is 0; the simplex stops
    // when its values differ by < 1e-7, which bounds the parameters to a few thousandths in
    // bias/scale and hundredths in power (the error is ~linear in each near the optimum).
    EXPECT_LT(fit.error, 1e-3);
    EXPECT_NEAR(fit.params.bias, 0.1, 0.02);
    EXPECT_NEAR(fit.params.scale, 0.6, 0.05);
    EXPECT_NEAR(fit.params.power, 2.5, 0.3);
}

TEST(RunFit, BeatsOrEqualsTheSeedAndSchlick) {
    const std::string dir = test::make_temp_dir("fit");
    FitOptions options;
    options.out_dir = dir;
    options.iors = {1.5};
    options.truth_spp = 4;
    options.max_evaluations = 40;
    const auto fit = run_fit(test::tiny_glass_scene(), options);
    ASSERT_EQ(fit["fits"].size(), 1u);
    const auto& row = fit["fits"][0];
    // Nelder-Mead keeps its best vertex and starts from the better of the two, on a deterministic
    // renderer: the fit can only be lower or equal.
    EXPECT_LE(row["fit"]["error"].get<double>(), row["seed"]["error"].get<double>());
    EXPECT_LE(row["fit"]["error"].get<double>(), row["schlick"]["error"].get<double>());
    EXPECT_TRUE(fs::exists(fs::path(dir) / "fit.json"));
    EXPECT_TRUE(fs::exists(fs::path(dir) / "charts" / "06_fresnel_fit.svg"));
    fs::remove_all(dir);
}

