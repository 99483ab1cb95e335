// The equirect lookup the reference reads by default: its polynomial atan2 against the C
// library's, the vectorised lookup against the plain one, and the convention at the seam and poles.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/scene/environment.h"
#include "glassbench/scene/equirect_map.h"

namespace glassbench {
namespace {

// A 16 x 8 map whose texel (i, j) holds (i, j, i + 16 j): every texel tells where it is.
Image index_image(int w = 16, int h = 8) {
    Image img(w, h, {"R", "G", "B"});
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            img.at(i, j, 0) = float(i);
            img.at(i, j, 1) = float(j);
            img.at(i, j, 2) = float(i + w * j);
        }
    return img;
}

TEST(EquirectMap, PolynomialAtan2AgreesWithTheLibraryToBetterThan1e11) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0.0;
    for (int k = 0; k < 200000; ++k) {
        const double y = u(rng), x = u(rng);
        worst = std::max(worst, std::abs(polynomial_atan2(y, x) - std::atan2(y, x)));
    }
    EXPECT_LT(worst, 1e-11);  // the fit's bound is 8.1e-12 (equirect_map.cpp)
    for (const auto& [y, x] : std::vector<std::pair<double, double>>{{0.0, 1.0}, {1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0},
                                                                      {1.0, 1.0}, {-1e-300, -1.0}, {1e-300, 1.0}, {1.0, 1e-300}})
        EXPECT_NEAR(polynomial_atan2(y, x), std::atan2(y, x), 1e-11) << y << "," << x;
    EXPECT_EQ(polynomial_atan2(0.0, 0.0), 0.0);
    EXPECT_EQ(polynomial_atan2(-0.0, -1.0), std::atan2(0.0, -1.0));  // a signed zero counts as +0 (documented)
}

TEST(EquirectMap, VectorisedLookupMatchesThePlainOne) {
    const EquirectMap map(index_image(64, 32));
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g;
    std::vector<glm::dvec3> d(5000);
    for (auto& v : d) v = glm::dvec3(g(rng), g(rng), g(rng));
    d[0] = {0, 1, 0}, d[1] = {0, -1, 0}, d[2] = {-1, 0, 0}, d[3] = {-1, 0, -0.0}, d[4] = {-1, 0, 1e-17};  // poles, seam
    d[5] = {0, 0, 0}, d[6] = {std::numeric_limits<double>::quiet_NaN(), 0, 1}, d[7] = {1e300, 1e300, 0};
    std::vector<glm::vec3> out(d.size());
    map.sample_many(d.data(), d.size(), out.data());
    for (std::size_t k = 0; k < d.size(); ++k) {
        const glm::vec3 want = map.sample(d[k]);
        // Texel coordinates differ by ~1e-9 texels (the polynomial's 1e-11 rad), which moves values
        // varying by at most 64 per texel by ~1e-7; the float weights and blends round at ~1e-7
        // relative of values up to 2048: 1e-6 relative plus 1e-6 covers both.
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[k][c], want[c], 1e-6 * std::abs(want[c]) + 1e-6) << k;
    }
}

TEST(EquirectMap, TexelCentresReadTheirTexelAndTheSeamWraps) {
    const EquirectMap map(index_image());
    // Texel (i, j)'s centre direction reads exactly its values.
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 16; ++i) {
            const glm::vec3 t = map.sample(equirect_to_direction((i + 0.5) / 16, (j + 0.5) / 8));
            EXPECT_NEAR(t.x, i, 1e-4);
            EXPECT_NEAR(t.y, j, 1e-4);
        }
    // u = 0 and u = 1 are one meridian: halfway between the last and the first column.
    const glm::vec3 a = map.sample(equirect_to_direction(0.0, 0.5)), b = map.sample(equirect_to_direction(1.0 - 1e-12, 0.5));
    EXPECT_NEAR(a.x, 7.5, 1e-6);  // (15 + 0) / 2
    EXPECT_NEAR(b.x, 7.5, 1e-6);
    EXPECT_NEAR(a.y, b.y, 1e-6);
}

TEST(EquirectMap, PolesClampToTheFirstAndLastRow) {
    const EquirectMap map(index_image());
    EXPECT_FLOAT_EQ(map.sample({0, 1, 0}).y, 0.0f);   // +Y: the top row
    EXPECT_FLOAT_EQ(map.sample({0, -1, 0}).y, 7.0f);  // -Y: the bottom row
    // Within half a texel of a pole the row does not change.
    EXPECT_FLOAT_EQ(map.sample(equirect_to_direction(0.3, 0.01)).y, 0.0f);
}

TEST(EquirectMap, EnvironmentSourceAppliesTheRotation) {
    Scene scene;
    scene.environment.kind = EnvironmentKind::procedural;
    scene.environment.procedural = ProceduralEnv::direction;
    scene.environment.rotation_deg = 90.0;
    const Environment env = Environment::load(scene);
    // A feature at +X of the environment appears at R_y(90) (+X) = -Z in the world.
    const glm::vec3 seen = env.source_radiance(glm::dvec3(0, 0, -1));
    const glm::vec3 want = procedural_radiance(ProceduralEnv::direction, glm::dvec3(1, 0, 0));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(seen[c], want[c], 1e-6);
}

TEST(EquirectMap, AutomaticFaceSizeFollowsTheSource) {
    EXPECT_EQ(automatic_face_size(EnvironmentKind::equirect, 1024), 512);
    EXPECT_EQ(automatic_face_size(EnvironmentKind::equirect, 8192), 2048);
    EXPECT_EQ(automatic_face_size(EnvironmentKind::equirect, 8), 16);
    EXPECT_EQ(automatic_face_size(EnvironmentKind::faces, 300), 300);
    EXPECT_EQ(automatic_face_size(EnvironmentKind::procedural, 0), 512);
}

}  // namespace
}  // namespace glassbench
