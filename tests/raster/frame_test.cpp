// Frame-level properties of the renderer: MSAA coverage against the sphere's exact projected area,
// flags and coverage kept apart in alpha, the mesh silhouette inside the true one, limits rejected
// up front (determinism: tests/determinism/).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include "glassbench/core/error.h"
#include "glassbench/raster/raster.h"
#include "raster_test_support.h"

namespace glassbench::test {
namespace {

double coverage_sum(const Image& image) {
    const int cov = image.channel_index("coverage");
    double sum = 0.0;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) sum += image.at(i, j, cov);
    return sum;
}

// Area in pixels of the unit sphere's silhouette seen from distance 4 on the optical axis: a disc
// of radius tan(asin(1/4)) / tan(fov/2) * height/2.
double silhouette_area(const Scene& s) {
    const double tan_alpha = std::tan(std::asin(s.sphere().radius / 4.0));
    const double rho = tan_alpha / std::tan(glm::radians(s.camera.fov_y) / 2.0) * s.camera.height / 2.0;
    return glm::pi<double>() * rho * rho;
}

TEST(RasterFrame, AnalyticMsaaCoverageMatchesTheProjectedDisc) {
    // Per-sample ray-sphere tests: the summed coverage is the disc area up to the rim pixels'
    // quantisation to quarters (|error| ~ perimeter * 1/8 / sqrt(N)); 0.5% is ~3x that at 128^2.
    Scene s = small_scene(128, "reflect");
    s.raster.geometry = GeometryMode::analytic;
    s.raster.msaa = 4;
    const Image image = render_raster(s, Environment::load(s));
    EXPECT_NEAR(coverage_sum(image), silhouette_area(s), 0.005 * silhouette_area(s));
    bool fractional = false;
    const int cov = image.channel_index("coverage");
    for (float v : {0.25f, 0.5f, 0.75f})
        for (int j = 0; j < 128 && !fractional; ++j)
            for (int i = 0; i < 128; ++i) fractional |= image.at(i, j, cov) == v;
    EXPECT_TRUE(fractional);  // resolved fractions, not a binary mask
}

TEST(RasterFrame, FlagsPackedInAlphaDecodeToWholeSamplesPerFlag) {
    // The flags share alpha with coverage (sphere_main.glsl). A bubble (index 1 in 1.33) drawn
    // with the seed's saturating coefficient, analytic and per sample at MSAA 4: total internal
    // reflection beyond 49 degrees of incidence, the clamp on an outer ring inside it (I.N > -0.26),
    // so rim pixels hold different fractions of coverage, tir and fresnel_clamped at once. Each
    // must decode to whole samples, none above coverage; the rings' edges must show fractions
    // distinct from coverage in both flags, or the fields would not be kept apart.
    Scene s = small_scene(96, "fresnel");
    s.material().ior = 1.0;
    s.material().ior_outside = 1.33;
    s.material().fresnel_approx = {0.1, 4.0, 5.0};
    s.raster.geometry = GeometryMode::analytic;
    s.raster.msaa = 4;
    const Image image = render_raster(s, Environment::load(s));
    const int cov = image.channel_index("coverage"), und = image.channel_index("undefined");
    const int tir = image.channel_index("tir"), clamped = image.channel_index("fresnel_clamped");
    int partial_tir = 0, partial_clamped = 0;
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i) {
            const float c = image.at(i, j, cov), t = image.at(i, j, tir), k = image.at(i, j, clamped);
            for (int ch : {cov, und, tir, clamped}) {
                const float v = image.at(i, j, ch);
                ASSERT_EQ(v * 4.0f, std::floor(v * 4.0f)) << i << "," << j << " channel " << ch;
                ASSERT_LE(v, c) << i << "," << j << " channel " << ch;
            }
            EXPECT_GE(image.at(i, j, und), t);  // unguarded: every tir sample is undefined
            partial_tir += t > 0.0f && t < c;
            partial_clamped += k > 0.0f && k < c && k != t;
        }
    EXPECT_GT(partial_tir, 20);  // both rings are ~100 pixels round at 96^2
    EXPECT_GT(partial_clamped, 20);
}

TEST(RasterFrame, MeshSilhouetteLiesInsideTheSphere) {
    // The UV mesh's vertices lie on the sphere, so its outline is an inscribed polygon: less area,
    // by about (2 pi / segments)^2 / 6 of the disc for the equator-facing outline.
    Scene s = small_scene(128, "reflect");
    s.raster.msaa = 4;
    s.sphere().segments = 12;
    s.sphere().rings = 6;
    const double mesh = coverage_sum(render_raster(s, Environment::load(s)));
    EXPECT_LT(mesh, 0.99 * silhouette_area(s));
    EXPECT_GT(mesh, 0.90 * silhouette_area(s));
}

TEST(RasterFrame, BackgroundOnlyHasNoCoverage) {
    const Image image = render_raster(small_scene(32, "background"), Environment::load(small_scene(32, "background")));
    EXPECT_EQ(coverage_sum(image), 0.0);
    EXPECT_EQ(image.channels, raster_channels());
}

TEST(RasterFrame, LimitsAreRejectedBeforeDrawing) {
    Scene s = small_scene(32, "reflect");
    const Environment env = Environment::load(s);
    s.camera.width = 20000;  // above GL_MAX_RENDERBUFFER_SIZE = 16384 on llvmpipe
    EXPECT_THROW(RasterRenderer(s, env), InputError);
    s.camera.width = 16384;
    s.camera.height = 16384;
    s.raster.msaa = 4;  // 34 GiB of render target
    EXPECT_THROW(RasterRenderer(s, env), InputError);
    s = small_scene(32, "no-such-method");
    try {
        RasterRenderer renderer(s, env);
        FAIL() << "an unknown method was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("sphere-exact"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace glassbench::test
