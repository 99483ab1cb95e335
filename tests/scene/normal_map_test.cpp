#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include "glassbench/scene/environment.h"
#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "glassbench/scene/normal_map.h"

using namespace glassbench;

TEST(SphereFrame, UvFollowsTheEquirectConventionAndTheFrameIsOrthonormal) {
    for (const glm::dvec3 n : {glm::dvec3(1, 0, 0), glm::dvec3(0.3, 0.5, -0.8), glm::dvec3(-0.2, -0.9, 0.1)}) {
        const SurfaceFrame f = sphere_frame(n);
        const glm::dvec2 uv = direction_to_equirect(n);
        EXPECT_NEAR(f.u, uv.x, 1e-12);
        EXPECT_NEAR(f.v, uv.y, 1e-12);
        EXPECT_NEAR(glm::dot(f.t, f.n), 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(f.b, f.n), 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(f.t, f.b), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(f.t), 1.0, 1e-12);
        EXPECT_NEAR(glm::length(f.b), 1.0, 1e-12);
    }
}

TEST(SphereFrame, TangentPointsAlongIncreasingUAndBitangentNorth) {
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.6, 0.3, 0.5));
    const SurfaceFrame f = sphere_frame(n);
    const double h = 1e-6;
    EXPECT_GT(sphere_frame(glm::normalize(n + h * f.t)).u, f.u);
    EXPECT_LT(sphere_frame(glm::normalize(n + h * f.b)).v, f.v);  // v counts from the top
    EXPECT_GT(f.b.y, 0.0);
}

TEST(SphereFrame, PerturbationWithZeroStrengthKeepsTheNormal) {
    const SurfaceFrame f = sphere_frame({0.0, 0.6, 0.8});
    const glm::dvec3 m = glm::normalize(glm::dvec3(0.3, -0.2, 0.9));
    EXPECT_LT(glm::length(perturb_normal(f, m, 0.0) - f.n), 1e-12);
    const glm::dvec3 p = perturb_normal(f, m, 1.0);
    EXPECT_NEAR(glm::dot(p, f.t), m.x, 1e-12);  // unit m at strength 1 maps through the frame
    EXPECT_NEAR(glm::dot(p, f.b), m.y, 1e-12);
}

TEST(NormalMap, BuiltinsAreUnitNormalsFacingOutwardAndNotFlat) {
    ASSERT_EQ(NormalMap::builtin_names().size(), 4u);
    for (const auto& name : NormalMap::builtin_names()) {
        const NormalMap map = NormalMap::builtin(name, 256, 128);
        double max_tilt = 0.0;
        for (int j = 0; j < map.height(); ++j)
            for (int i = 0; i < map.width(); ++i) {
                const glm::vec3 m = map.texel(i, j);
                EXPECT_NEAR(glm::length(m), 1.0f, 1e-5f);
                EXPECT_GT(m.z, 0.0f);
                max_tilt = std::max(max_tilt, double(std::sqrt(m.x * m.x + m.y * m.y)));
            }
        EXPECT_GT(max_tilt, 0.05) << name;  // a visible bump: at least ~3 degrees of tilt
    }
    EXPECT_THROW(NormalMap::builtin("nope"), InputError);
}

TEST(NormalMap, SamplingIsGlBilinearWithWrappingU) {
    const NormalMap map = NormalMap::builtin("waves", 64, 32);
    EXPECT_LT(glm::length(map.sample((5 + 0.5) / 64.0, (7 + 0.5) / 32.0) - map.texel(5, 7)), 1e-6f);
    // u = 0 lies halfway between the last and the first column (GL_REPEAT).
    const glm::vec3 seam = map.sample(0.0, (3 + 0.5) / 32.0);
    EXPECT_LT(glm::length(seam - 0.5f * (map.texel(0, 3) + map.texel(63, 3))), 1e-6f);
    EXPECT_LT(glm::length(map.sample(1.0, 0.3) - map.sample(0.0, 0.3)), 1e-6f);
}

TEST(NormalMap, ImagesDecodeTheUsualHalfOffsetEncoding) {
    Image img(4, 2, {"R", "G", "B"});
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            img.at(x, y, 0) = 0.5f;
            img.at(x, y, 1) = 0.5f;
            img.at(x, y, 2) = 1.0f;
        }
    const std::string path = (std::filesystem::temp_directory_path() / "glassbench_flat_normals.png").string();
    write_png(path, img, PngOptions{0.0f, false});
    const NormalMap map = NormalMap::from_image(path);
    // 0.5 is stored as code 128 (128/255 = 0.50196): m.x = 2*0.50196 - 1 = 0.0039 before normalising.
    EXPECT_NEAR(map.texel(2, 1).x, 0.0f, 0.005f);
    EXPECT_NEAR(map.texel(2, 1).z, 1.0f, 1e-4f);
}
