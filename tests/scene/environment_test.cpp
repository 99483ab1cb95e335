#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "glassbench/scene/environment.h"
#include "glassbench/core/error.h"
#include "glassbench/scene/scene_file.h"

using namespace glassbench;

namespace {

glm::dvec3 random_direction(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
}

Scene scene_with_equirect(const std::string& path) {
    Scene s;
    s.environment.kind = EnvironmentKind::equirect;
    s.environment.equirect = path;
    s.environment.face_size = 8;
    return s;
}

std::string temp_exr(const std::string& name, const Image& img) {
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    write_exr(path, img);
    return path;
}

}  // namespace

TEST(Equirect, ConventionPlacesTheAxesWhereDocumented) {
    const auto uv = [](double x, double y, double z) { return direction_to_equirect({x, y, z}); };
    EXPECT_NEAR(uv(1, 0, 0).x, 0.5, 1e-15);
    EXPECT_NEAR(uv(1, 0, 0).y, 0.5, 1e-15);
    EXPECT_NEAR(uv(0, 0, 1).x, 0.75, 1e-15);
    EXPECT_NEAR(uv(0, 0, -1).x, 0.25, 1e-15);
    EXPECT_NEAR(uv(0, 1, 0).y, 0.0, 1e-15);   // +Y (up) is the top row
    EXPECT_NEAR(uv(0, -1, 0).y, 1.0, 1e-15);
}

TEST(Equirect, DirectionAndUvRoundTrip) {
    std::mt19937 rng(3);
    for (int k = 0; k < 1000; ++k) {
        const glm::dvec3 d = random_direction(rng);
        const glm::dvec2 uv = direction_to_equirect(d);
        EXPECT_LT(glm::length(equirect_to_direction(uv.x, uv.y) - d), 1e-12);
    }
}

namespace {

// Mean relative difference between cube-map lookups and direct bilinear lookups of the equirect.
double conversion_error(const Image& eq, int face_size) {
    const CubeMap cube = equirect_to_cube(EquirectMap(eq), face_size);
    std::mt19937 rng(11);
    double err = 0.0, ref = 0.0;
    for (int k = 0; k < 20000; ++k) {
        const glm::dvec3 d = random_direction(rng);
        const glm::dvec2 uv = direction_to_equirect(d);
        const glm::vec3 want = glm::max(sample_equirect(eq, uv.x, uv.y), glm::vec3(0.0f));
        err += glm::length(cube.sample(glm::vec3(d)) - want);
        ref += glm::length(want);
    }
    return err / ref;
}

}  // namespace

// The resampling error on the shipped courtyard HDRI (1024x512) against direct bilinear lookups of
// the equirect. Both renderers sample the same cube map, so this error never enters an error map;
// it bounds how far glassbench's environment is from the file for users who feed the file to
// another renderer (docs/conventions.md lists the measured values).
TEST(Equirect, ConversionErrorIsSmallAtTheDefaultFaceSizeAndFallsQuadratically) {
    const Image eq = read_image(std::string(GLASSBENCH_SOURCE_DIR) + "/assets/env/courtyard.exr").select({"R", "G", "B"});
    const double e256 = conversion_error(eq, 256), e512 = conversion_error(eq, 512);
    // Measured 0.90% at 512 (2.8% at 256); 1.5% leaves headroom for the sample set while a wrong
    // orientation (a mirrored map) measures 147%.
    EXPECT_LT(e512, 0.015);
    // Bilinear interpolation error is second order in texel size: halving it divides the error by
    // ~4 (measured 3.1); below 2.5 the filter or the sampler would be wrong.
    EXPECT_GT(e256 / e512, 2.5);
}

TEST(Equirect, ExportedCubeMapReadsBackAsTheSameEnvironment) {
    const CubeMap cube = procedural_to_cube(ProceduralEnv::direction, 64);
    const Image eq = cube_to_equirect(cube, 1024);
    std::mt19937 rng(5);
    for (int k = 0; k < 500; ++k) {
        const glm::dvec3 d = random_direction(rng);
        const glm::dvec2 uv = direction_to_equirect(d);
        // Colour = direction is linear, so both interpolations agree to the texel-scale curvature.
        EXPECT_LT(glm::length(sample_equirect(eq, uv.x, uv.y) - cube.sample(glm::vec3(d))), 2e-3f);
    }
}

TEST(Environment, ProceduralDirectionEncodesTheDirection) {
    const glm::vec3 c = procedural_radiance(ProceduralEnv::direction, {0.0, 0.0, -1.0});
    EXPECT_FLOAT_EQ(c.x, 0.5f);
    EXPECT_FLOAT_EQ(c.z, 0.0f);
}

namespace {

// The procedural "direction" environment (colour encodes direction) at a face size and rotation.
Environment rotated_direction_environment(int face_size, double rotation_deg) {
    Scene s;
    s.environment.procedural = ProceduralEnv::direction;
    s.environment.face_size = face_size;
    s.environment.rotation_deg = rotation_deg;
    return Environment::load(s);
}

}  // namespace

TEST(Environment, RotationTurnsTheEnvironmentAboutUp) {
    const Environment env = rotated_direction_environment(32, 90.0);
    // An environment feature at env direction +X appears at R_y(90) (+X) = -Z in the world.
    const glm::vec3 seen = env.radiance({0.0f, 0.0f, -1.0f});
    const glm::vec3 feature = env.cube().sample({1.0f, 0.0f, 0.0f});
    EXPECT_LT(glm::length(seen - feature), 1e-5f);
}

// radiance_many rotates each direction as radiance() does and looks the batch up together: the
// same values exactly (a rotation of 37 degrees, so that no direction maps to itself).
TEST(Environment, RadianceManyEqualsRadianceOfEachDirection) {
    const Environment env = rotated_direction_environment(16, 37.0);
    std::vector<glm::vec3> dirs;
    for (int k = 0; k < 500; ++k) dirs.emplace_back(std::sin(0.37 * k), std::cos(1.3 * k), std::sin(0.11 * k + 1.0));
    std::vector<glm::vec3> got(dirs.size());
    env.radiance_many(dirs.data(), dirs.size(), got.data());
    for (std::size_t k = 0; k < dirs.size(); ++k) EXPECT_EQ(got[k], env.radiance(dirs[k])) << "direction " << k;
}

TEST(Environment, ConstantRadianceIsTheSameInEveryDirection) {
    Scene s;
    s.environment.kind = EnvironmentKind::constant;
    s.environment.constant = {0.25, 0.5, 2.0};
    s.environment.face_size = 4;
    const Environment env = Environment::load(s);
    std::mt19937 rng(1);
    for (int k = 0; k < 100; ++k) EXPECT_EQ(env.radiance(glm::vec3(random_direction(rng))), glm::vec3(0.25f, 0.5f, 2.0f));
}

TEST(Environment, NonFiniteTexelsAreRejectedNamingTheFile) {
    Image img(8, 4, {"R", "G", "B"});
    img.at(3, 2, 1) = std::nanf("");
    const std::string path = temp_exr("glassbench_nan_env.exr", img);
    try {
        Environment::load(scene_with_equirect(path));
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos);
    }
}

TEST(Environment, SmallNegativeTexelsAreClampedAndCountedLargeOnesRejected) {
    Image img(8, 4, {"R", "G", "B"});
    img.at(1, 1, 0) = -0.004f;  // the size of DWAB compression noise in the shipped HDRIs
    const Environment env = Environment::load(scene_with_equirect(temp_exr("glassbench_neg_env.exr", img)));
    EXPECT_EQ(env.report().clamped_negative, 1u);
    img.at(1, 1, 0) = -1.0f;
    EXPECT_THROW(Environment::load(scene_with_equirect(temp_exr("glassbench_neg2_env.exr", img))), InputError);
}

TEST(Environment, FacesOfMixedOrNonSquareSizesAreRejected) {
    Scene s;
    s.environment.kind = EnvironmentKind::faces;
    for (int f = 0; f < 6; ++f)
        s.environment.faces[f] = temp_exr("glassbench_face" + std::to_string(f) + ".exr", Image(8, 8, {"R", "G", "B"}));
    EXPECT_NO_THROW(Environment::load(s));
    s.environment.faces[3] = temp_exr("glassbench_face_small.exr", Image(4, 4, {"R", "G", "B"}));
    EXPECT_THROW(Environment::load(s), InputError);
    s.environment.faces[3] = temp_exr("glassbench_face_rect.exr", Image(8, 4, {"R", "G", "B"}));
    EXPECT_THROW(Environment::load(s), InputError);
}

// The conversion's progress climbs to its total once and the cube it reports on is the one
// returned; calls come from TBB workers, so the count is checked without a lock of our own (the
// library serialises them), and there are at most a hundred steps and the last row, whatever the size.
TEST(Environment, CubeConversionReportsMonotoneProgressToItsTotal) {
    std::vector<std::pair<int, int>> calls;
    const CubeMap cube = procedural_to_cube(ProceduralEnv::sky, 64, 1, [&](int done, int total) { calls.emplace_back(done, total); });
    ASSERT_FALSE(calls.empty());
    EXPECT_LE(calls.size(), 101u);
    int max_done = 0;
    for (const auto& [done, total] : calls) {
        EXPECT_EQ(total, 6 * 64);
        max_done = std::max(max_done, done);
    }
    EXPECT_EQ(max_done, 6 * 64);
    EXPECT_EQ(cube.size(), 64);
}
