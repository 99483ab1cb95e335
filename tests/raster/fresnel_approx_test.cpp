// RasterRenderer::set_fresnel_approx: changing the empirical Fresnel parameters between frames of
// one renderer must give exactly the frame a new renderer built with those parameters draws
// (llvmpipe is deterministic, platform notes), and bad parameters are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "glassbench/core/error.h"
#include "glassbench/raster/raster.h"
#include "raster_test_support.h"

namespace glassbench::test {
namespace {

TEST(SetFresnelApprox, MatchesAFreshRendererBitForBit) {
    Scene scene = small_scene(32, "fresnel");
    const Environment env = Environment::load(scene);
    RasterRenderer raster(scene, env);
    const Image before = raster.render();
    const FresnelApprox changed{0.04, 0.96, 3.0};
    raster.set_fresnel_approx(changed);
    const Image after = raster.render();
    scene.material().fresnel_approx = changed;
    const Image fresh = render_raster(scene, env);
    EXPECT_EQ(after.pixels, fresh.pixels);
    // The parameters must reach the shader: a different bias changes the sphere's pixels.
    EXPECT_NE(after.pixels, before.pixels);
}

TEST(SetFresnelApprox, RejectsNegativePowerAndNonFinite) {
    const Scene scene = small_scene(16, "fresnel");
    RasterRenderer raster(scene, Environment::load(scene));
    EXPECT_THROW(raster.set_fresnel_approx({0.0, 1.0, -1.0}), InputError);
    EXPECT_THROW(raster.set_fresnel_approx({std::nan(""), 1.0, 5.0}), InputError);
}

}  // namespace
}  // namespace glassbench::test
