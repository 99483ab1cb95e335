// Energy conservation of the split ray tree: without absorption the weights of all branches of a
// camera ray, plus the reported cut tail, sum to exactly 1.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/scene/environment.h"
#include "glassbench/raytrace/reference.h"
#include "test_scenes.h"

namespace glassbench {
namespace {

// Sum of the leaves' radiance weights plus the tail, per channel.
glm::dvec3 accounted(const RayTree& tree) {
    glm::dvec3 sum = tree.tail;
    for (const PathLeaf& l : tree.leaves) sum += l.weight();
    return sum;
}

void expect_conserved(const Scene& scene, const char* what) {
    const SceneAssets assets = SceneAssets::load(scene);
    const ReferenceRenderer renderer(scene, assets);
    const Camera& cam = renderer.camera();
    for (int y = 0; y < cam.height(); ++y)
        for (int x = 0; x < cam.width(); ++x) {
            const RayTree tree = renderer.trace(cam.ray(x + 0.5, y + 0.5));
            const glm::dvec3 e = accounted(tree);
            // R + T = 1 at every interface in double precision; ~40 interfaces add ~1e-14 of rounding.
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(e[c], 1.0, 1e-12) << what << " pixel " << x << "," << y;
        }
}

TEST(Energy, BranchWeightsPlusTailSumToOne) {
    expect_conserved(test::white_scene(24, 24), "glass");
}

TEST(Energy, ConservedForBubbleDispersionAveragedAndMirror) {
    Scene bubble = test::white_scene(24, 24);
    bubble.material().ior = 1.0;
    bubble.material().ior_outside = 1.33;
    expect_conserved(bubble, "bubble");
    Scene disp = test::white_scene(24, 24);
    disp.material().dispersion = glm::dvec3(1.5, 1.6, 1.7);
    expect_conserved(disp, "dispersion");
    Scene avg = test::white_scene(24, 24);
    avg.material().polarization = Polarization::average;
    expect_conserved(avg, "average");
    Scene mirror = test::white_scene(24, 24);
    mirror.material().kind = MaterialKind::mirror;
    expect_conserved(mirror, "mirror");
}

TEST(Energy, ConservedWithNormalMapAndMesh) {
    Scene bumps = test::white_scene(24, 24);
    bumps.material().normal_map.builtin = "bumps";
    bumps.material().normal_map.strength = 4.0;
    expect_conserved(bumps, "normal map");
    Scene mesh = test::white_scene(24, 24);
    mesh.reference.geometry = GeometryMode::mesh;
    mesh.sphere().segments = 24;
    mesh.sphere().rings = 12;
    expect_conserved(mesh, "mesh");
}

TEST(Energy, EachPolarisationIsConservedOnItsOwn) {
    // With a tiny cut-off and enough depth the s and p trees each carry all of their light: the
    // tail is then below 1e-9 (checked), so sum(ws) and sum(wp) are 1 within 2e-9.
    Scene scene = test::white_scene(16, 16);
    scene.reference.min_weight = 1e-12;
    scene.reference.max_depth = 1024;
    const Environment env = Environment::load(scene);
    const ReferenceRenderer renderer(scene, env);
    for (double x : {0.0, 0.3, 0.7, 0.95}) {
        const RayTree tree = renderer.trace(Ray{glm::dvec3(0.0, 0.0, 4.0), glm::normalize(glm::dvec3(x / 4.0, 0.0, -1.0))});
        ASSERT_TRUE(tree.hit);
        ASSERT_LT(tree.tail.x, 1e-9);
        glm::dvec3 s(0.0), p(0.0);
        for (const PathLeaf& l : tree.leaves) s += l.weight_s, p += l.weight_p;
        EXPECT_NEAR(s.x, 1.0, 2e-9) << x;
        EXPECT_NEAR(p.x, 1.0, 2e-9) << x;
    }
}

TEST(Energy, WhiteEnvironmentRendersOneMinusTheReportedTail) {
    // At infinity and on a sphere just around the glass (and off its centre): a white environment
    // looks white from wherever a ray leaves, so the furnace holds at any distance.
    for (const double distance : {std::numeric_limits<double>::infinity(), 4.5}) {
        Scene scene = test::white_scene(32, 32);
        scene.reference.spp = 4;
        scene.environment.distance = distance;
        if (std::isfinite(distance)) scene.environment.center = glm::dvec3(0.2, -0.1, 0.3);
        const Environment env = Environment::load(scene);
        const ReferenceImage out = ReferenceRenderer(scene, env).render();
        const int tail = out.image.channel_index("tail");
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                // The image is float: 1e-6 covers its rounding; every channel has the same tail here.
                EXPECT_NEAR(out.image.at(x, y, 0) + out.image.at(x, y, tail), 1.0, 1e-6) << x << "," << y << ", R " << distance;
                EXPECT_LE(out.image.at(x, y, tail), out.stats.max_tail);
            }
        EXPECT_NEAR(out.stats.tail_radiance_bound, out.stats.max_tail, 1e-6);  // brightest texel is 1
    }
}

TEST(Energy, AbsorptionOnlyRemovesLight) {
    Scene scene = test::white_scene(16, 16);
    scene.material().absorption = glm::dvec3(0.0, 0.5, 3.0);
    const Environment env = Environment::load(scene);
    const ReferenceRenderer renderer(scene, env);
    const RayTree tree = renderer.trace(Ray{glm::dvec3(0.0, 0.0, 4.0), glm::dvec3(0.0, 0.0, -1.0)});
    const glm::dvec3 e = accounted(tree);
    EXPECT_NEAR(e.x, 1.0, 1e-12);  // no absorption in R
    EXPECT_LT(e.y, e.x);
    EXPECT_LT(e.z, e.y);
    // Through the centre: T^2 exp(-2 sigma) dominates; 0.04 of light is reflected first.
    EXPECT_GT(e.z, 0.04);
}


// The white furnace at the default settings (16 stratified samples, min_weight and max_depth as
// Scene gives them): the depth is cut by weight, so no pixel loses more than 1e-5 of its light,
// rim pixels included, from nearly index-matched glass to diamond-like indices and for a bubble.
struct FurnaceCase {
    const char* name;
    double ior, outside;
};

class WhiteFurnace : public ::testing::TestWithParam<FurnaceCase> {};

TEST_P(WhiteFurnace, EveryPixelWithinOnePartIn1e5AtTheDefaults) {
    Scene scene;
    scene.source = "<test>";
    scene.camera.width = scene.camera.height = 64;
    scene.environment.kind = EnvironmentKind::constant;
    scene.environment.constant = glm::dvec3(1.0);
    scene.material().ior = GetParam().ior;
    scene.material().ior_outside = GetParam().outside;
    const Environment env = Environment::load(scene);
    const ReferenceImage out = ReferenceRenderer(scene, env).render();
    double worst = 0.0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(out.image.at(x, y, c)) - 1.0));
    EXPECT_LE(worst, 1e-5) << GetParam().name;
    EXPECT_LE(out.stats.max_tail, 1e-5) << GetParam().name;  // the reported bound says the same
}

INSTANTIATE_TEST_SUITE_P(Defaults, WhiteFurnace,
                         ::testing::Values(FurnaceCase{"n1_01", 1.01, 1.0}, FurnaceCase{"n1_2", 1.2, 1.0},
                                           FurnaceCase{"n1_5", 1.5, 1.0}, FurnaceCase{"n2", 2.0, 1.0},
                                           FurnaceCase{"n2_5", 2.5, 1.0}, FurnaceCase{"n3", 3.0, 1.0},
                                           FurnaceCase{"bubble", 1.0, 1.33}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace glassbench
