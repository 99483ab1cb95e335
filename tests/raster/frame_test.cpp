// Frame-level properties of the renderer: MSAA coverage against the sphere's exact projected area,
// the mesh silhouette inside the true one, limits rejected up front (determinism: tests/determinism/).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include "glassbench/error.h"
#include "glassbench/raster.h"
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
    const double tan_alpha = std::tan(std::asin(s.sphere.radius / 4.0));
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

TEST(RasterFrame, MeshSilhouetteLiesInsideTheSphere) {
    // The UV mesh's vertices lie on the sphere, so its outline is an inscribed polygon: less area,
    // by about (2 pi / segments)^2 / 6 of the disc for the equator-facing outline.
    Scene s = small_scene(128, "reflect");
    s.raster.msaa = 4;
    s.sphere.segments = 12;
    s.sphere.rings = 6;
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
    s.camera.width = 20000;  // above GL_MAX_RENDERBUFFER_SIZE = 16384 on llvmpipe
    EXPECT_THROW(RasterRenderer{s}, InputError);
    s.camera.width = 16384;
    s.camera.height = 16384;
    s.raster.msaa = 4;  // 34 GiB of render target
    EXPECT_THROW(RasterRenderer{s}, InputError);
    s = small_scene(32, "no-such-method");
    try {
        RasterRenderer renderer(s);
        FAIL() << "an unknown method was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("sphere-exact"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace glassbench::test
