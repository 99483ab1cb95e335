#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_binary.h"
#include "test_images.h"

namespace glassbench {
namespace {

namespace fs = std::filesystem;
using test::run_glassbench;

// Reference: grey 0.5 with a coverage disc; tests differ from it by a constant offset in R.
Image with_disc(float r) {
    return test::with_channel(test::solid_rgb(64, 64, r, 0.5f, 0.5f), "coverage",
                              [](int x, int y) { return std::hypot(x - 31.5, y - 31.5) < 20 ? 1.0f : 0.0f; });
}

class CheckCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir = test::make_temp_dir("check-cli");
        ref = test::write_test_image(dir, "ref.exr", with_disc(0.5f));
        near = test::write_test_image(dir, "near.exr", with_disc(0.52f));
        far = test::write_test_image(dir, "far.exr", with_disc(0.8f));
        // abs.mean of the pairs: identical 0, near 0.02/3 = 0.0067, far 0.3/3 = 0.1.
        bounds = dir + "/b.json";
        test::write_file(bounds, R"({"bounds": [
            {"region": "object", "quantity": "abs.mean", "warn_above": 0.005, "fail_above": 0.05, "warn_below": 1e-9},
            {"region": "background", "quantity": "psnr", "fail_below": 10}]})");
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string dir, ref, near, far, bounds;
};

TEST_F(CheckCli, ExitCodesArePassWarnFail) {
    auto pass_bounds = dir + "/pass.json";
    test::write_file(pass_bounds, R"({"bounds": [{"region": "object", "quantity": "abs.mean", "fail_above": 0.05}]})");
    const auto pass = run_glassbench({"check", "--bounds", pass_bounds, ref, near});
    EXPECT_EQ(pass.exit_code, 0) << pass.err;
    EXPECT_TRUE(pass.err.empty()) << pass.err;
    const auto warn = run_glassbench({"check", "--bounds", bounds, ref, near});
    EXPECT_EQ(warn.exit_code, 2) << warn.err;
    EXPECT_NE(warn.out.find("WARN  object"), std::string::npos) << warn.out;
    const auto fail = run_glassbench({"check", "--bounds", bounds, ref, far});
    EXPECT_EQ(fail.exit_code, 1) << fail.err;
    EXPECT_NE(fail.out.find("crosses fail_above 0.05"), std::string::npos) << fail.out;
    // Identical images: the error is suspiciously exact, a warning (not a pass).
    const auto exact = run_glassbench({"check", "--bounds", bounds, ref, ref});
    EXPECT_EQ(exact.exit_code, 2) << exact.out;
    EXPECT_NE(exact.out.find("crosses warn_below"), std::string::npos) << exact.out;
}

TEST_F(CheckCli, DirectoryPairsByNameAndReportsTheWorstVerdict) {
    fs::create_directories(dir + "/pairs/reference");
    fs::create_directories(dir + "/pairs/test");
    for (const char* name : {"a.exr", "b.exr"}) fs::copy_file(ref, dir + "/pairs/reference/" + name);
    fs::copy_file(near, dir + "/pairs/test/a.exr");
    fs::copy_file(far, dir + "/pairs/test/b.exr");
    const auto r = run_glassbench({"check", "--bounds", bounds, "--dir", dir + "/pairs", "--json", dir + "/c.json"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    std::ifstream in(dir + "/c.json");
    const auto j = nlohmann::json::parse(in);
    ASSERT_EQ(j["pairs"].size(), 2u);
    EXPECT_EQ(j["pairs"][0]["verdict"], "WARN");
    EXPECT_EQ(j["pairs"][1]["verdict"], "FAIL");
    EXPECT_EQ(j["exit_code"], 1);
}

}  // namespace
}  // namespace glassbench
