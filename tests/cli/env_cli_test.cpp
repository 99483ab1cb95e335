#include <gtest/gtest.h>

#include <filesystem>

#include "glassbench/core/image.h"
#include "run_binary.h"

using namespace glassbench;
using namespace glassbench::test;
namespace fs = std::filesystem;

namespace {

std::string small_scene(const std::string& dir, const std::string& env) {
    const std::string path = dir + "/scene.json";
    write_file(path, R"({"environment": )" + env + "}");
    return path;
}

}  // namespace

TEST(EnvCli, WritesSixFacesAndAnEquirectAndNamesThemOnStdout) {
    const std::string dir = make_temp_dir("envcli");
    const std::string scene = small_scene(dir, R"({"procedural": "direction", "face_size": 16})");
    const RunResult r = run_glassbench({"env", "--scene", scene, "--faces", dir + "/env.exr", "--equirect", dir + "/eq.exr", "--width", "64"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* s : {"px", "nx", "py", "ny", "pz", "nz"}) {
        const std::string face = dir + "/env_" + s + ".exr";
        EXPECT_TRUE(fs::exists(face)) << face;
        EXPECT_NE(r.out.find(face), std::string::npos);
        EXPECT_EQ(read_image(face).width, 16);
    }
    const Image eq = read_image(dir + "/eq.exr");
    EXPECT_EQ(eq.width, 64);
    EXPECT_EQ(eq.height, 32);
    fs::remove_all(dir);
}

// A lat-long map is 2:1; any other aspect is stretched, which the user is told (not an error).
TEST(EnvCli, NonTwoToOneEquirectIsNoted) {
    const std::string dir = make_temp_dir("envcli");
    write_exr(dir + "/square.exr", Image(16, 16, {"R", "G", "B"}));
    const std::string scene = small_scene(dir, R"({"equirect": "square.exr", "face_size": 8})");
    const RunResult r = run_glassbench({"env", "--scene", scene, "--equirect", dir + "/eq.exr", "--width", "16"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("glassbench: note: environment: square.exr is 16x16, not 2:1"), std::string::npos) << r.err;
    fs::remove_all(dir);
}


// PNG exports are tone-mapped like the renderers' (core/image.h): one stop darker halves every
// linear value before the sRGB encoding, so each 8-bit texel is at most its undimmed value and
// the brightest ones drop; an EXR export keeps linear floats and may be half.
TEST(EnvCli, FaceExportsTakeTheExposureAndTheExrChoices) {
    const std::string dir = make_temp_dir("envcli_tone");
    const std::string scene = small_scene(dir, R"({"procedural": "direction", "face_size": 16})");
    ASSERT_EQ(run_glassbench({"env", "--scene", scene, "--faces", dir + "/a.png"}).exit_code, 0);
    const RunResult dim = run_glassbench({"env", "--scene", scene, "--faces", dir + "/b.png", "--exposure", "-1", "--tonemap", "aces"});
    ASSERT_EQ(dim.exit_code, 0) << dim.err;
    const Image a = read_image(dir + "/a_px.png"), b = read_image(dir + "/b_px.png");
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    double sum_a = 0, sum_b = 0;
    for (std::size_t k = 0; k < a.pixels.size(); ++k) sum_a += a.pixels[k], sum_b += b.pixels[k];
    EXPECT_LT(sum_b, sum_a);
    ASSERT_EQ(run_glassbench({"env", "--scene", scene, "--equirect", dir + "/eq.exr", "--width", "32", "--half"}).exit_code, 0);
    EXPECT_EQ(read_image(dir + "/eq.exr").width, 32);
    fs::remove_all(dir);
}
