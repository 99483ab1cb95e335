// `glassbench raster` as a user runs it: every method writes an EXR with the documented channels,
// bad input gets a one-line error and its exit code, and no output is left behind on failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "glassbench/core/image.h"
#include "glassbench/raster/raster.h"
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
        const RunResult r = run_glassbench({"raster", "--scene", scene, "--method", method, "-o", out, "--msaa", "2",
                                            "--geometry", "analytic", "--bounces", "3"});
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

TEST_F(CliFixture, UnknownMethodListsTheValidOnes) {
    const RunResult r = run_glassbench({"raster", "--scene", scene, "--method", "shiny", "-o", dir + "/x.exr"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_NE(r.err.find("sphere-exact"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/x.exr"));
}

TEST_F(CliFixture, UnknownMethodInTheSceneFileIsBadInput) {
    write_file(scene, R"({"raster": {"method": "shiny"}})");
    const RunResult r = run_glassbench({"raster", "--scene", scene, "-o", dir + "/x.exr"});
    EXPECT_EQ(r.exit_code, 4);
    EXPECT_NE(r.err.find("raster.method"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("fresnel-exact"), std::string::npos) << r.err;
}

TEST_F(CliFixture, BadMsaaIsAUsageError) {
    const RunResult r = run_glassbench({"raster", "--scene", scene, "--msaa", "3", "-o", dir + "/x.exr"});
    EXPECT_EQ(r.exit_code, 3);
}

TEST_F(CliFixture, TooLargeARenderTargetIsRefusedUpFront) {
    write_file(scene, R"({"camera": {"width": 16384, "height": 16384}})");
    const RunResult r = run_glassbench({"raster", "--scene", scene, "--msaa", "4", "-o", dir + "/x.exr"});
    EXPECT_EQ(r.exit_code, 4);
    EXPECT_NE(r.err.find("GiB"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/x.exr"));
}

TEST_F(CliFixture, MissingOutputDirectoryIsAnOutputError) {
    const RunResult r = run_glassbench({"raster", "--scene", scene, "-o", dir + "/no/such/dir/x.exr"});
    EXPECT_EQ(r.exit_code, 5);
}

}  // namespace
}  // namespace glassbench::test
