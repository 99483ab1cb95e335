#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_binary.h"
#include "test_images.h"

namespace glassbench {
namespace {

namespace fs = std::filesystem;
using test::run_glassbench;

class CompareCli : public ::testing::Test {
protected:
    void SetUp() override { dir = test::make_temp_dir("compare-cli"); }
    void TearDown() override { fs::remove_all(dir); }
    std::string path(const std::string& name) const { return dir + "/" + name; }
    std::string write(const std::string& name, const Image& img) const { return test::write_test_image(dir, name, img); }
    std::string dir;
};

// A 64x64 pair with structured, non-trivial differences.
Image pattern(float phase) {
    return test::grey_rgb(64, 64, [phase](int x, int y) { return 0.5f + 0.4f * std::sin(0.3f * x + phase) * std::cos(0.2f * y); });
}

nlohmann::json read_json(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

double idiff_value(const std::string& out, const std::string& label) {
    std::smatch m;
    const std::regex re(label + R"(\s*=\s*([-+0-9.eE]+))");
    if (!std::regex_search(out, m, re)) ADD_FAILURE() << "idiff printed no " << label << ":\n" << out;
    return m.empty() ? NAN : std::stod(m[1]);
}

void expect_one_line_error(const test::RunResult& r, int code, const std::string& needle) {
    EXPECT_EQ(r.exit_code, code) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST_F(CompareCli, MeanRmsPsnrAndMaxAgreeWithIdiff) {
    const std::string a = write("a.exr", pattern(0)), b = write("b.exr", pattern(0.3f));
    const auto r = run_glassbench({"compare", a, b, "--json", path("c.json")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto idiff = test::run_program("/usr/bin/idiff", {a, b});
    const auto q = read_json(path("c.json"))["regions"]["image"];
    // idiff prints 6 significant digits, hence the relative tolerance of 1e-5.
    const double mean = idiff_value(idiff.out, "Mean error"), rms = idiff_value(idiff.out, "RMS error");
    const double psnr = idiff_value(idiff.out, "Peak SNR"), max = idiff_value(idiff.out, "Max error");
    EXPECT_NEAR(q["maps"]["abs"]["mean"].get<double>(), mean, 1e-5 * mean);
    EXPECT_NEAR(q["quantities"]["rmse"].get<double>(), rms, 1e-5 * rms);
    EXPECT_NEAR(q["quantities"]["psnr"].get<double>(), psnr, 1e-5 * psnr);
    double our_max = 0;
    for (const char* c : {"abs.R", "abs.G", "abs.B"}) our_max = std::max(our_max, q["maps"][c]["max"].get<double>());
    EXPECT_NEAR(our_max, max, 1e-5 * max);
}

TEST_F(CompareCli, IdenticalImagesPrintInfinitePsnrAndJsonNull) {
    const std::string a = write("a.png", pattern(0));
    const auto r = run_glassbench({"compare", a, a, "--json", path("c.json"), "--metric", "abs"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("inf"), std::string::npos) << r.out;
    const auto j = read_json(path("c.json"));
    EXPECT_TRUE(j["regions"]["image"]["quantities"]["psnr"].is_null());
    EXPECT_EQ(j["regions"]["image"]["maps"]["flip"]["max"].get<double>(), 0.0);
    EXPECT_EQ(j["options"]["flip"]["used"], "ldr");  // 8-bit PNG in [0, 1]
    EXPECT_EQ(j["reference"]["path"], "a.png");  // relative to the JSON's own directory (docs/compare.md)
}

// A constant pair r = 0.2, t = 0.3 gives rel = 0.1 / (0.2 + eps) exactly; the JSON records eps.
TEST_F(CompareCli, RelativeEpsilonOptionSetsTheDenominatorAndIsRecorded) {
    const std::string a = write("a.exr", test::grey_rgb(16, 16, [](int, int) { return 0.2f; }));
    const std::string b = write("b.exr", test::grey_rgb(16, 16, [](int, int) { return 0.3f; }));
    for (const double eps : {0.01, 0.3}) {
        const auto r = run_glassbench({"compare", a, b, "--json", path("c.json"), "--relative-epsilon", std::to_string(eps)});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const auto j = read_json(path("c.json"));
        // Float arithmetic on values near 0.1-0.5: a few float ulps, far below the 2x change tested.
        EXPECT_NEAR(j["regions"]["image"]["maps"]["rel"]["mean"].get<double>(), 0.1 / (0.2 + eps), 1e-6);
        EXPECT_NEAR(j["options"]["relative_epsilon"].get<double>(), eps, 1e-7);
    }
    expect_one_line_error(run_glassbench({"compare", a, b, "--relative-epsilon", "0"}), 3, "--relative-epsilon");
}

TEST_F(CompareCli, CoverageChannelGivesFourRegionsInJsonAndCsv) {
    auto cov = [](int x, int y) { return std::hypot(x - 31.5, y - 31.5) < 20 ? 1.0f : 0.0f; };
    const std::string a = write("a.exr", test::with_channel(pattern(0), "coverage", cov));
    const std::string b = write("b.exr", test::with_channel(pattern(0.2f), "coverage", cov));
    for (int run = 0; run < 2; ++run) {
        const auto r = run_glassbench({"compare", a, b, "-o", path("out"), "--csv", path("rows.csv")});
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    const auto j = read_json(path("out/compare.json"));
    std::size_t total = 0;
    for (const char* region : {"object", "background", "silhouette"}) total += j["regions"][region]["pixels"].get<std::size_t>();
    EXPECT_EQ(total, 64u * 64u);
    EXPECT_TRUE(fs::exists(path("out/maps.exr")));
    const Image heat = read_image(path("out/heatmap.png")), sheet = read_image(path("out/sheet.png"));
    EXPECT_GT(heat.width, 64);  // map plus colour bar
    EXPECT_EQ(sheet.width, 2 * (64 + 8) + heat.width);
    EXPECT_EQ(read_image(path("out/maps.exr")).channels.size(), 17u);
    std::ifstream csv(path("rows.csv"));
    const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 2 * 4);  // header, then 4 regions per run
}

TEST_F(CompareCli, HdrAndJpegInputsAreCompared) {
    // Radiance .hdr (float, so HDR-FLIP) and JPEG (8-bit sRGB, so LDR-FLIP) as a user might bring.
    const std::string a = write("a.hdr", pattern(0)), b = write("b.hdr", pattern(0.2f));
    const auto hdr = run_glassbench({"compare", a, b, "--json", path("h.json")});
    ASSERT_EQ(hdr.exit_code, 0) << hdr.err;
    EXPECT_EQ(read_json(path("h.json"))["options"]["flip"]["used"], "hdr");
    const std::string png = write("a.png", pattern(0)), jpg = path("a.jpg");
    ASSERT_EQ(test::run_program("/usr/bin/oiiotool", {png, "-o", jpg}).exit_code, 0);
    const auto ldr = run_glassbench({"compare", png, jpg, "--json", path("j.json")});
    ASSERT_EQ(ldr.exit_code, 0) << ldr.err;
    const auto j = read_json(path("j.json"));
    EXPECT_EQ(j["options"]["flip"]["used"], "ldr");
    // JPEG's lossy coding leaves a small but non-zero error.
    EXPECT_GT(j["regions"]["image"]["maps"]["abs"]["mean"].get<double>(), 0.0);
    EXPECT_LT(j["regions"]["image"]["maps"]["abs"]["mean"].get<double>(), 0.05);
}

TEST_F(CompareCli, CsvWithOtherColumnsIsRefusedAndLeftUntouched) {
    const std::string a = write("a.exr", pattern(0));
    test::write_file(path("rows.csv"), "some,other,header\n1,2,3\n");
    const auto r = run_glassbench({"compare", a, a, "--csv", path("rows.csv"), "--json", path("c.json")});
    expect_one_line_error(r, 4, "different columns");
    EXPECT_FALSE(fs::exists(path("c.json")));  // refused before any output
    std::ifstream csv(path("rows.csv"));
    const std::string text((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "some,other,header\n1,2,3\n");
}

TEST_F(CompareCli, NonFiniteExcludeReportsTheCount) {
    const std::string a = write("a.exr", pattern(0));
    Image nan_img = pattern(0);
    nan_img.at(5, 5, 1) = NAN;
    nan_img.at(6, 5, 0) = -INFINITY;
    const std::string nan = write("nan.exr", nan_img);
    const auto r = run_glassbench({"compare", a, nan, "--nonfinite", "exclude", "--json", path("c.json")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("excluded   2 pixel(s)"), std::string::npos) << r.out;
    const auto j = read_json(path("c.json"));
    EXPECT_EQ(j["excluded_pixels"], 2);
    EXPECT_EQ(j["test"]["nonfinite"], 2);
    EXPECT_EQ(j["regions"]["image"]["pixels"], 64 * 64 - 2);
    EXPECT_EQ(j["regions"]["image"]["maps"]["abs"]["max"].get<double>(), 0.0);  // the rest is identical
}

}  // namespace
}  // namespace glassbench
