// Numerical stability of the environment and the CPU cube-map sampler: degenerate, denormal and
// huge directions and huge radiances never produce NaN or Inf (docs/conventions.md, "Degenerate
// directions" and "Radiance range").
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <xmmintrin.h>

#include "glassbench/scene/environment.h"
#include "glassbench/core/error.h"
#include "glassbench/scene/scene_file.h"

using namespace glassbench;

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A smooth, face-distinct cube map: the direction colour map of the procedural environment.
const CubeMap& direction_cube() {
    static const CubeMap cube = procedural_to_cube(ProceduralEnv::direction, 8);
    return cube;
}

std::vector<glm::vec3> random_directions(int n) {
    std::mt19937 rng(6);
    std::normal_distribution<float> g;
    std::vector<glm::vec3> out;
    for (int i = 0; i < n; ++i) out.push_back(glm::normalize(glm::vec3(g(rng), g(rng), g(rng))));
    return out;
}

Environment constant_environment(double value, int face_size) {
    Scene s;
    s.environment.kind = EnvironmentKind::constant;
    s.environment.constant = glm::dvec3(value);
    s.environment.face_size = face_size;
    return Environment::load(s);
}

// Sets denormals-are-zero and flush-to-zero for this thread (as Embree render threads do), restored on exit.
struct DenormalsAreZero {
    unsigned saved = _mm_getcsr();
    DenormalsAreZero() { _mm_setcsr(saved | 0x8040); }
    ~DenormalsAreZero() { _mm_setcsr(saved); }
};

}  // namespace

// llvmpipe reads the centre of the +Z face for the zero vector (-Z for z = -0); the CPU sampler
// does the same (raster tests check it against llvmpipe), and non-finite directions read +Z too.
TEST(CubeMapStability, ZeroDirectionSamplesTheCentreOfPlusZ) {
    const CubeMap& c = direction_cube();
    const glm::vec3 zero = c.sample(glm::vec3(0.0f)), plus_z = c.sample(glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_TRUE(finite(zero));
    EXPECT_EQ(zero, plus_z);
    EXPECT_EQ(c.sample_nearest(glm::vec3(0.0f)), c.sample_nearest(glm::vec3(0.0f, 0.0f, 1.0f)));
    EXPECT_EQ(c.sample(glm::vec3(0.0f, 0.0f, -0.0f)), c.sample(glm::vec3(0.0f, 0.0f, -1.0f)));
}

TEST(CubeMapStability, NonFiniteDirectionsSampleTheCentreOfPlusZ) {
    const CubeMap& c = direction_cube();
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const glm::vec3 plus_z = c.sample(glm::vec3(0.0f, 0.0f, 1.0f));
    for (const glm::vec3& d : {glm::vec3(nan, 0, 0), glm::vec3(0, nan, 1), glm::vec3(inf, 0, 0), glm::vec3(1, -inf, inf),
                               glm::vec3(nan, nan, nan)})
        EXPECT_EQ(c.sample(d), plus_z) << d.x << " " << d.y << " " << d.z;
}

// Scaling by 2^127 is exact in float, so the sample must equal the unit direction's bit for bit,
// although 1/|ma| of the scaled direction would be a denormal.
TEST(CubeMapStability, HugeDirectionsSampleExactlyLikeTheUnitDirection) {
    const CubeMap& c = direction_cube();
    for (const glm::vec3& d : random_directions(2000)) {
        const glm::vec3 huge(std::ldexp(d.x, 127), std::ldexp(d.y, 127), std::ldexp(d.z, 127));
        ASSERT_EQ(c.sample(huge), c.sample(d)) << d.x << " " << d.y << " " << d.z;
    }
    EXPECT_EQ(c.sample(glm::vec3(std::numeric_limits<float>::max(), 0.0f, 0.0f)), c.sample(glm::vec3(1, 0, 0)));
}

// Scaled by 2^-130 the components become denormals with >= 19 significant bits relative to the
// major axis, so (s, t) move by <= 2^-19 and, on this map whose texels differ by <= 0.25 between
// neighbours (8 texels over a range of 1 per face), the sample by <= 2^-19 * 8 * 0.25 < 1e-5.
TEST(CubeMapStability, DenormalDirectionsSampleLikeTheUnitDirection) {
    const CubeMap& c = direction_cube();
    for (const glm::vec3& d : random_directions(2000)) {
        const glm::vec3 tiny(std::ldexp(d.x, -130), std::ldexp(d.y, -130), std::ldexp(d.z, -130));
        const glm::vec3 a = c.sample(tiny), b = c.sample(d);
        ASSERT_TRUE(finite(a));
        ASSERT_LE(glm::length(a - b), 1e-5f) << d.x << " " << d.y << " " << d.z;
    }
    EXPECT_EQ(c.sample(glm::vec3(0.0f, 0.0f, std::numeric_limits<float>::denorm_min())), c.sample(glm::vec3(0, 0, 1)));
}

// With DAZ a denormal direction reads as the zero vector, so it must give the zero-vector result.
TEST(CubeMapStability, DenormalDirectionUnderDenormalsAreZeroIsTheZeroDirection) {
    const CubeMap& c = direction_cube();
    const glm::vec3 zero = c.sample(glm::vec3(0.0f));
    const DenormalsAreZero daz;
    const glm::vec3 d(0.0f, std::ldexp(0.5f, -130), std::ldexp(0.7f, -130));
    EXPECT_EQ(c.sample(d), zero);
}

// Bilinear weights sum to 1 and the corner texel is a mean, so a constant map must come back
// exactly, everywhere, including the eight cube corners and the face edges.
TEST(EnvironmentStability, ConstantOf1e5IsReturnedExactlyInEveryDirection) {
    const Environment env = constant_environment(1e5, 8);
    std::vector<glm::vec3> dirs = random_directions(5000);
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
            for (int z = -1; z <= 1; ++z) dirs.emplace_back(float(x), float(y), float(z));
    for (const glm::vec3& d : dirs) ASSERT_EQ(env.radiance(d), glm::vec3(1e5f)) << d.x << " " << d.y << " " << d.z;
}

TEST(EnvironmentStability, LargestAcceptedConstantStaysFiniteAtTheCorners) {
    const Environment env = constant_environment(kMaxRadiance, 4);
    for (const glm::vec3& d : {glm::vec3(1, 1, 1), glm::vec3(-1, 1, -1), glm::vec3(0.3f, -1, 1)})
        EXPECT_TRUE(finite(env.radiance(d)));
}

// A sun: a 2x2-texel patch of 1e5 in a black 64x32 equirect. Box filtering and bilinear lookups
// are convex combinations, so every value must stay finite and within [0, 1e5].
TEST(EnvironmentStability, SunOf1e5GivesFiniteRadianceWithinItsRange) {
    Image eq(64, 32, {"R", "G", "B"});
    for (int y = 10; y < 12; ++y)
        for (int x = 20; x < 22; ++x)
            for (int c = 0; c < 3; ++c) eq.at(x, y, c) = 1e5f;
    const CubeMap cube = equirect_to_cube(EquirectMap(eq), 16);
    float peak = 0.0f;
    for (int f = 0; f < 6; ++f)
        for (float v : cube.face_data(f)) {
            ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1e5f) << v;
            peak = std::max(peak, v);
        }
    EXPECT_GT(peak, 1e3f) << "the sun must survive the conversion";
    const Environment env(cube, 0.0);
    for (const glm::vec3& d : random_directions(5000)) {
        const glm::vec3 L = env.radiance(d);
        ASSERT_TRUE(finite(L) && L.x >= 0.0f && L.x <= 1e5f);
    }
}

TEST(EnvironmentStability, RadianceAboveTheLimitIsRejectedAsBadInput) {
    const nlohmann::json doc = {{"environment", {{"constant", {1e31, 0.0, 0.0}}}}};
    EXPECT_THROW(parse_scene(doc, "s.json", "."), InputError);
    const nlohmann::json ok = {{"environment", {{"constant", {1e30, 0.0, 0.0}}}}};
    EXPECT_NO_THROW(parse_scene(ok, "s.json", "."));
}
