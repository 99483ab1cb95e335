// The cube map built from each environment kind is bitwise identical across runs and with 1 or 2
// TBB threads: both renderers read it, so any nondeterminism here would show up in every error map.
#include <filesystem>
#include <string>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "bitwise.h"
#include "glassbench/scene/environment.h"
#include "glassbench/core/image.h"
#include "run_binary.h"

using namespace glassbench;
using namespace glassbench::test;

namespace {

// Every texel of the six faces, and the equirect export `env` writes (sampled through the cube).
std::vector<float> cube_and_export(const Scene& scene) {
    const Environment env = Environment::load(scene);
    std::vector<float> out;
    for (int f = 0; f < 6; ++f) out.insert(out.end(), env.cube().face_data(f).begin(), env.cube().face_data(f).end());
    const Image eq = cube_to_equirect(env.cube(), 64);
    out.insert(out.end(), eq.pixels.begin(), eq.pixels.end());
    return out;
}

Scene scene_of(EnvironmentKind kind, int face_size) {
    Scene s;
    s.environment.kind = kind;
    s.environment.face_size = face_size;
    s.environment.rotation_deg = 30.0;
    return s;
}

}  // namespace

TEST(EnvironmentDeterminism, ProceduralSkyCubeIsBitwiseStableAcrossRunsAndThreads) {
    Scene s = scene_of(EnvironmentKind::procedural, 32);
    s.environment.procedural = ProceduralEnv::sky;
    expect_bitwise_deterministic([&] { return cube_and_export(s); });
}

TEST(EnvironmentDeterminism, ProceduralDirectionCubeIsBitwiseStableAcrossRunsAndThreads) {
    Scene s = scene_of(EnvironmentKind::procedural, 32);
    s.environment.procedural = ProceduralEnv::direction;
    expect_bitwise_deterministic([&] { return cube_and_export(s); });
}

TEST(EnvironmentDeterminism, ConstantCubeIsBitwiseStableAcrossRunsAndThreads) {
    Scene s = scene_of(EnvironmentKind::constant, 16);
    s.environment.constant = {0.3, 1e5, 7.0};
    expect_bitwise_deterministic([&] { return cube_and_export(s); });
}

// The shipped courtyard (1024x512, lossy DWAB with small negatives clamped) at a small face size.
TEST(EnvironmentDeterminism, EquirectCubeIsBitwiseStableAcrossRunsAndThreads) {
    Scene s = scene_of(EnvironmentKind::equirect, 32);
    s.environment.equirect = GLASSBENCH_SOURCE_DIR "/assets/env/courtyard.exr";
    expect_bitwise_deterministic([&] { return cube_and_export(s); });
}

TEST(EnvironmentDeterminism, SixFacesCubeIsBitwiseStableAcrossRunsAndThreads) {
    const std::string dir = make_temp_dir("determinism");
    const auto faces = cube_to_face_images(procedural_to_cube(ProceduralEnv::sky, 16));
    Scene s = scene_of(EnvironmentKind::faces, 16);
    for (int f = 0; f < 6; ++f) {
        s.environment.faces[f] = dir + "/face_" + face_suffixes()[f] + ".exr";
        write_exr(s.environment.faces[f], faces[f]);
    }
    expect_bitwise_deterministic([&] { return cube_and_export(s); });
    std::filesystem::remove_all(dir);
}

// The checker itself must be able to fail: a producer that changes with the thread count is caught.
TEST(EnvironmentDeterminism, CheckerDetectsOutputThatDependsOnTheThreadCount) {
    const auto thread_dependent = [] {
        return std::vector<float>{float(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism))};
    };
    EXPECT_NONFATAL_FAILURE(expect_bitwise_deterministic(thread_dependent, {1, 2}, 1), "differs from the first run");
    EXPECT_EQ(first_bitwise_difference({1.0f, 0.0f}, {1.0f, -0.0f}), 1) << "-0 and +0 differ in bits";
}
