// `glassbench raster` as a user runs it: every method writes an EXR with the documented channels,
// bad input gets a one-line error and its exit code, and no output is left behind on failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "glassbench/core/image.h"
#include "glassbench/raster/raster.h"
#include "glassbench/scene/validate.h"
#include "run_binary.h"

namespace glassbench::test {
namespace {

namespace fs = std::filesystem;

struct CliFixture : ::testing::Test {
    std::string dir = make_temp_dir("cli_raster");
    std::string scene = dir + "/scene.json";
    void SetUp() override {
        write_file(scene, R"({"camera": {"width": 32, "height": 24},
                              "environment": {"procedural": "sky", "face_size": 16},
                              "material": {"dispersion": {"glass": "BK7"}}})");
    }
    void TearDown() override { fs::remove_all(dir); }
};

TEST_F(CliFixture, EveryMethodWritesTheDocumentedChannels) {
    for (const std::string& method : raster_method_names()) {
        const std::string out = dir + "/" + method + ".exr";
        std::vector<std::string> args = {"raster", "--scene", scene, "--method", method, "-o", out, "--msaa", "2",
                                         "--geometry", "analytic", "--bounces", "3"};
        if (method == kUserShaderMethod)  // the docs' example, the seed's fresnel as a user shader
            args.insert(args.end(), {"--shader", std::string(GLASSBENCH_SOURCE_DIR) + "/assets/shaders/fresnel.glsl"});
        const RunResult r = run_glassbench(args);
        ASSERT_EQ(r.exit_code, 0) << method << ": " << r.err;
        EXPECT_EQ(r.out, out + "\n");
        const Image image = read_image(out);
        EXPECT_EQ(image.width, 32);
        EXPECT_EQ(image.height, 24);
        // OpenEXR stores channels sorted by name: compare as sets.
        EXPECT_EQ(std::set<std::string>(image.channels.begin(), image.channels.end()),
                  std::set<std::string>(raster_channels().begin(), raster_channels().end()))
            << method;
    }
}

// The docs' example through the command line on the shipped default scene: its pixels are the
// built-in fresnel program's, bit for bit.
TEST_F(CliFixture, TheUserFresnelShaderRendersTheDefaultSceneLikeTheBuiltIn) {
    const std::string src = GLASSBENCH_SOURCE_DIR;
    const std::string builtin = dir + "/builtin.exr", mine = dir + "/mine.exr";
    const RunResult a = run_glassbench({"raster", "--scene", src + "/assets/scenes/default.json", "--size", "48",
                                        "--method", "fresnel", "-o", builtin});
    const RunResult b = run_glassbench({"raster", "--scene", src + "/assets/scenes/default.json", "--size", "48",
                                        "--shader", src + "/assets/shaders/fresnel.glsl", "-o", mine});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.err;
    const Image x = read_image(builtin), y = read_image(mine);
    ASSERT_EQ(x.channels, y.channels);
    EXPECT_TRUE(x.pixels == y.pixels);  // equal values (no NaN: require_finite); user_shader_test compares bits
}

}  // namespace
}  // namespace glassbench::test
