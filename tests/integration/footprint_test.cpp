// One pixel footprint for both renderers: a "grid" reference at spp n*n and a raster at ssaa n look
// up their background in the same directions, so with the reference reading the raster's cube map
// their backgrounds agree to float precision, and with the reference reading the source the
// background's difference is exactly the cube map's resampling error that `glassbench env` reports.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "glassbench/raster/raster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/scene.h"

namespace glassbench {
namespace {

Scene courtyard_scene(int size, int n) {
    Scene scene;
    scene.source = "<test>";
    scene.base_dir = GLASSBENCH_SOURCE_DIR "/assets";
    scene.camera.width = scene.camera.height = size;
    scene.environment.kind = EnvironmentKind::equirect;
    scene.environment.equirect = "env/courtyard.exr";
    scene.reference.spp = n * n;
    scene.reference.sampling = PixelSampling::grid;
    scene.raster.ssaa = n;
    scene.raster.background = BackgroundRays::exact;
    return scene;
}

// Background pixels: neither renderer covers any of the pixel with the sphere.
bool background(const Image& ref, const Image& raster, int x, int y) {
    return ref.at(x, y, ref.channel_index("coverage")) == 0.0f && raster.at(x, y, raster.channel_index("coverage")) == 0.0f;
}

// Per background pixel, the largest channel's |ref - raster| / max(|ref|, 1), sorted.
std::vector<double> background_differences(const Scene& scene) {
    const Environment env = Environment::load(scene);
    const Image ref = ReferenceRenderer(scene, env).render().image;
    const Image raster = render_raster(scene, env);
    std::vector<double> relative;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            if (!background(ref, raster, x, y)) continue;
            double worst = 0.0;
            for (int c = 0; c < 3; ++c) {
                const double r = ref.at(x, y, c), t = raster.at(x, y, c);
                worst = std::max(worst, std::abs(r - t) / std::max(std::abs(r), 1.0));
            }
            relative.push_back(worst);
        }
    std::sort(relative.begin(), relative.end());
    return relative;
}

class MatchedFootprint : public ::testing::TestWithParam<int> {};

TEST_P(MatchedFootprint, CubeReferenceAndSupersampledRasterShareTheirBackground) {
    const int n = GetParam();
    Scene scene = courtyard_scene(32, n);
    scene.reference.environment = EnvironmentLookup::cube;
    const std::vector<double> relative = background_differences(scene);
    ASSERT_GT(relative.size(), 300u);
    // The exact background computes each fragment's direction with the reference camera's double
    // operations and rounds it to float as the reference does, so both samplers get the same float
    // direction and the same texels; what may differ is the samplers' float texel arithmetic
    // (cube_sampler_test: within 1e-5 on [0, 1] texels). Measured: 0 on every pixel, n = 1 ... 8.
    EXPECT_LE(relative.back(), 1e-5) << "ssaa " << n;
}

// The seed's skybox (raster.background "seed", the default of `glassbench raster`) interpolates
// M_tex times the quad's corners across the screen in float: a few float ulps (~2e-7 rad) off the
// reference's direction. On the courtyard's detail (about 0.5 per 3e-3 rad texel at face size 512)
// that moves a pixel by ~3e-5 of max(|ref|, 1), on the sun's rim (20 per texel) by up to ~1.5e-4;
// the n x n box filter averages the independent roundings down. Measured p99 1.8e-5 at n = 1 and
// below 1e-5 from n = 2, max below 2e-4: why matched footprints draw the exact background.
TEST_P(MatchedFootprint, SeedSkyboxBackgroundIsWithinFloatRoundingOfTheReference) {
    const int n = GetParam();
    Scene scene = courtyard_scene(32, n);
    scene.reference.environment = EnvironmentLookup::cube;
    scene.raster.background = BackgroundRays::seed;
    const std::vector<double> relative = background_differences(scene);
    ASSERT_GT(relative.size(), 300u);
    EXPECT_LE(relative[relative.size() * 99 / 100], n == 1 ? 4e-5 : 1e-5) << "ssaa " << n;
    EXPECT_LE(relative.back(), 2e-4) << "ssaa " << n;
}

INSTANTIATE_TEST_SUITE_P(Sides, MatchedFootprint, ::testing::Values(1, 2, 4, 8));

TEST(MatchedFootprint, SourceReferenceBackgroundDiffersByTheCubeResamplingError) {
    const Scene scene = courtyard_scene(48, 1);
    const Environment env = Environment::load(scene);
    const Image ref = ReferenceRenderer(scene, env).render().image;
    const Image raster = render_raster(scene, env);
    double sum = 0.0;
    int pixels = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            if (!background(ref, raster, x, y)) continue;
            ++pixels;
            for (int c = 0; c < 3; ++c) sum += std::abs(double(ref.at(x, y, c)) - double(raster.at(x, y, c))) / 3.0;
        }
    const ResamplingError reported = resampling_error(env, background_directions(scene));
    ASSERT_GT(pixels, 0);
    // env reports over the pixel centres whose rays miss the analytic sphere; the renderers'
    // backgrounds are those pixels up to a few on the rim, where coverage rounds differently.
    EXPECT_NEAR(static_cast<double>(pixels), static_cast<double>(reported.directions), 0.01 * reported.directions);
    // The two means are over the same directions and texels but for those rim pixels and the GPU's
    // float directions: 2% of the mean (itself ~0.02 at face size 512) bounds both.
    EXPECT_GT(reported.mean, 1e-3);
    EXPECT_NEAR(sum / pixels, reported.mean, 0.02 * reported.mean);
}

TEST(MatchedFootprint, SphereExactDropsNoMoreThan1e5OfTheWeightByDefault) {
    Scene scene;
    scene.source = "<test>";
    scene.camera.width = scene.camera.height = 64;
    scene.environment.kind = EnvironmentKind::constant;
    scene.environment.constant = glm::dvec3(1.0);
    scene.raster.method = "sphere-exact";
    scene.raster.geometry = GeometryMode::analytic;
    for (const double ior : {1.2, 1.52, 2.5}) {
        scene.material().ior = ior;
        const Image image = render_raster(scene, Environment::load(scene));
        double worst = 0.0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(image.at(x, y, c)) - 1.0));
        // 1e-5 of weight dropped at most, plus the shader's float arithmetic over the bounces
        // (~1e-6 per pixel, measured below 3e-6).
        EXPECT_LE(worst, 1.5e-5) << "ior " << ior;
    }
}

}  // namespace
}  // namespace glassbench
