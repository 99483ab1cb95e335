// The command-line habits of oiiotool and idiff, seen from the real binary: --version, --quiet and
// --verbose, overrides and a scene on standard input ("-" as stdout: output_cli_test.cpp; bad
// command lines are cases of tests/bad_inputs/cases/cli_habits.json).
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "glassbench/core/image.h"
#include "run_binary.h"

using namespace glassbench;
using namespace glassbench::test;
namespace fs = std::filesystem;

namespace {

const nlohmann::json tiny_scene = {{"camera", {{"width", 16}, {"height", 16}}},
                                   {"environment", {{"procedural", "sky"}, {"face_size", 8}}}};

std::string write_tiny_scene(const std::string& dir, const nlohmann::json& scene = tiny_scene) {
    const std::string path = dir + "/scene.json";
    write_file(path, scene.dump());
    return path;
}

}  // namespace

TEST(CliHabits, VersionFlagAndCommandPrintTheSameVersions) {
    const RunResult flag = run_glassbench({"--version"});
    const RunResult command = run_glassbench({"version"});
    ASSERT_EQ(flag.exit_code, 0) << flag.err;
    ASSERT_EQ(command.exit_code, 0) << command.err;
    EXPECT_EQ(flag.out, command.out);
    for (const char* line : {"glassbench ", "(git ", "\nEmbree ", "\nOpenImageIO ", "\nOpenGL "})
        EXPECT_NE(flag.out.find(line), std::string::npos) << line << " missing in:\n" << flag.out;
    EXPECT_NE(flag.out.find("Mesa"), std::string::npos) << "llvmpipe reports the Mesa release:\n" << flag.out;
}

TEST(CliHabits, QuietSilencesNotesAndVerboseAddsTheScene) {
    const std::string dir = make_temp_dir("habits");
    const std::string scene = write_tiny_scene(dir);
    const std::vector<std::string> raster{"raster", "--scene", scene, "-o", dir + "/r.exr"};
    const RunResult normal = run_glassbench(raster);
    ASSERT_EQ(normal.exit_code, 0) << normal.err;
    EXPECT_NE(normal.err.find("note: raster fresnel"), std::string::npos) << normal.err;
    std::vector<std::string> quiet = raster;
    quiet.insert(quiet.begin(), "--quiet");
    const RunResult q = run_glassbench(quiet);
    ASSERT_EQ(q.exit_code, 0) << q.err;
    EXPECT_EQ(q.err, "");
    std::vector<std::string> verbose = raster;
    verbose.push_back("--verbose");  // global flags may follow the command
    const RunResult v = run_glassbench(verbose);
    ASSERT_EQ(v.exit_code, 0) << v.err;
    EXPECT_NE(v.err.find("note: scene " + scene + ": 16x16"), std::string::npos) << v.err;
    fs::remove_all(dir);
}

// Overrides and stdin give bit-identical pixels to the same values written into a file: the raster
// is deterministic for identical inputs (tests/determinism), so the tolerance is zero.
TEST(CliHabits, SceneFromStdinWithOverridesRendersAsTheEditedFile) {
    const std::string dir = make_temp_dir("habits");
    const std::string scene = write_tiny_scene(dir);
    nlohmann::json edited = tiny_scene;
    edited["camera"] = {{"width", 20}, {"height", 10}, {"eye", {0, 0, 5}}};
    edited["material"] = {{"ior", 1.6}};
    edited["raster"] = {{"method", "reflect"}};
    const std::string edited_path = dir + "/edited.json";
    write_file(edited_path, edited.dump());
    const RunResult a = run_glassbench({"raster", "--scene", "-", "-o", dir + "/a.exr", "--size", "20x10", "--set",
                                        "material.ior=1.6", "--set", "camera.eye=[0,0,5]", "--set", "raster.method=reflect"},
                                       scene);
    const RunResult b = run_glassbench({"raster", "--scene", edited_path, "-o", dir + "/b.exr"});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.err;
    const Image ia = read_image(dir + "/a.exr"), ib = read_image(dir + "/b.exr");
    EXPECT_EQ(ia.width, 20);
    EXPECT_EQ(ia.height, 10);
    EXPECT_EQ(ia.pixels, ib.pixels);
    fs::remove_all(dir);
}

// A sweep loads the environment through the experiments library, which hands its notes to the app:
// the courtyard's clamped negative texels are told once, though both points (two indices, one
// environment file) read it.
TEST(CliHabits, SweepTellsAnEnvironmentsNoteOncePerFile) {
    const std::string dir = make_temp_dir("habits_sweep");
    const nlohmann::json spec = {
        {"scene", {{"camera", {{"width", 8}, {"height", 8}}},
                   {"environment", {{"equirect", GLASSBENCH_SOURCE_DIR "/assets/env/courtyard.exr"}, {"face_size", 16}}}}},
        {"truth", {{"spp", 1}}},
        {"raster_frames", 1},
        {"axes", {{{"path", "material.ior"}, {"values", {1.3, 1.5}}}}}};
    write_file(dir + "/spec.json", spec.dump());
    const RunResult r = run_glassbench({"sweep", dir + "/spec.json", "-o", dir + "/out"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string note = "negative texel value(s)";
    const auto first = r.err.find(note);
    ASSERT_NE(first, std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(note, first + 1), std::string::npos) << r.err;
    fs::remove_all(dir);
}
