#include <filesystem>
#include <fstream>

#include <fmt/format.h>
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
    // dir/pairs for --dir: a.exr (ref against near) and b.exr (ref against far).
    void make_pairs() const {
        fs::create_directories(dir + "/pairs/reference");
        fs::create_directories(dir + "/pairs/test");
        for (const char* name : {"a.exr", "b.exr"}) fs::copy_file(ref, dir + "/pairs/reference/" + name);
        fs::copy_file(near, dir + "/pairs/test/a.exr");
        fs::copy_file(far, dir + "/pairs/test/b.exr");
    }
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
    make_pairs();
    const auto r = run_glassbench({"check", "--bounds", bounds, "--dir", dir + "/pairs", "--json", dir + "/c.json"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    std::ifstream in(dir + "/c.json");
    const auto j = nlohmann::json::parse(in);
    ASSERT_EQ(j["pairs"].size(), 2u);
    EXPECT_EQ(j["pairs"][0]["verdict"], "WARN");
    EXPECT_EQ(j["pairs"][1]["verdict"], "FAIL");
    EXPECT_EQ(j["exit_code"], 1);
}


bool in_disc(int x, int y) { return std::hypot(x - 31.5, y - 31.5) < 20; }

// The disc's share of the image, in percent.
double disc_percent() {
    int n = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) n += in_disc(x, y);
    return 100.0 * n / 4096.0;  // 1264 pixels: 30.86%
}

// idiff's semantics: a pixel fails over --fail; the pair fails when more than --failpercent of the
// pixels do (default 0: any pixel). Here only the disc's 30.9% of pixels differ, by 0.02 / 3 in abs.
TEST_F(CheckCli, InlineThresholdsWorkWithoutABoundsFile) {
    Image disc_only = with_disc(0.5f);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            if (in_disc(x, y)) disc_only.at(x, y, 0) = 0.52f;
    near = test::write_test_image(dir, "disc_only.exr", disc_only);
    const auto fail = run_glassbench({"check", ref, near, "--fail", "0.005"});
    EXPECT_EQ(fail.exit_code, 1) << fail.err;
    EXPECT_NE(fail.out.find(fmt::format("FAIL  image       abs > 0.005 (% of pixels) = {:.6g}  crosses fail_above 0", disc_percent())),
              std::string::npos) << fail.out;
    const auto pass = run_glassbench({"check", ref, near, "--fail", "0.005", "--failpercent", "35"});
    EXPECT_EQ(pass.exit_code, 0) << pass.out;
    EXPECT_NE(pass.out.find("limits fail_above 35"), std::string::npos) << pass.out;
    const auto above = run_glassbench({"check", ref, near, "--fail", "0.007"});  // above every pixel's 0.0067
    EXPECT_EQ(above.exit_code, 0) << above.out;
    const auto warn = run_glassbench({"check", ref, near, "--fail", "0.005", "--failpercent", "35", "--warn", "0.001", "--warnpercent", "10"});
    EXPECT_EQ(warn.exit_code, 2) << warn.out;
    // In the object region every pixel differs, so 35% allowed is crossed there.
    const auto object = run_glassbench({"check", ref, near, "--fail", "0.005", "--failpercent", "35", "--region", "object"});
    EXPECT_EQ(object.exit_code, 1) << object.out;
}

TEST_F(CheckCli, PassLinesShowTheValueAndTheLimits) {
    auto pass_bounds = dir + "/pass.json";
    test::write_file(pass_bounds, R"({"bounds": [{"region": "object", "quantity": "abs.mean", "warn_above": 0.04, "fail_above": 0.05}]})");
    const auto r = run_glassbench({"check", "--bounds", pass_bounds, ref, near});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("PASS  object      abs.mean               = 0.00666"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("limits warn_above 0.04, fail_above 0.05"), std::string::npos) << r.out;
}

// A CI run over a directory: the JUnit report counts a testcase per bound and a failure per
// crossed one; artifacts are drawn for the failing pair only.
TEST_F(CheckCli, JunitReportAndArtifactsOfTheFailingPair) {
    make_pairs();
    const std::string junit = dir + "/junit.xml", art = dir + "/art/nested";
    const auto r = run_glassbench({"check", "--dir", dir + "/pairs", "--fail", "0.05", "--junit", junit, "--artifacts", art});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const std::string xml = test::read_file(junit);
    EXPECT_NE(xml.find("<testsuites name=\"glassbench check\" tests=\"2\" failures=\"1\" errors=\"0\">"), std::string::npos) << xml;
    EXPECT_NE(xml.find("<failure type=\"FAIL\" message=\"abs &gt; 0.05 (% of pixels) = "), std::string::npos) << xml;
    EXPECT_FALSE(fs::exists(art + "/a.exr.heatmap.png"));
    const Image sheet = read_image(art + "/b.exr.sheet.png");
    EXPECT_GT(sheet.width, 2 * 64);  // reference | test | heatmap with its colour bar
    EXPECT_GT(read_image(art + "/b.exr.heatmap.png").width, 64);
    // Bad input found once the artifacts' directory exists (a file without a partner) leaves
    // neither the report nor that directory.
    fs::remove_all(dir + "/art");
    fs::remove(junit);
    fs::copy_file(ref, dir + "/pairs/reference/c.exr");
    const auto bad = run_glassbench({"check", "--dir", dir + "/pairs", "--fail", "0.05", "--junit", junit, "--artifacts", art});
    EXPECT_EQ(bad.exit_code, 4) << bad.err;
    EXPECT_FALSE(fs::exists(junit));
    EXPECT_FALSE(fs::exists(dir + "/art"));
}

}  // namespace
}  // namespace glassbench
