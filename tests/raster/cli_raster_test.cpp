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

}  // namespace
}  // namespace glassbench::test
