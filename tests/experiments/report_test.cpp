#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <nlohmann/json.hpp>

#include "glassbench/core/error.h"
#include "glassbench/experiments/html_report.h"
#include "glassbench/scene/provenance.h"
#include "report_fixture.h"
#include "run_binary.h"

using namespace glassbench;
namespace fs = std::filesystem;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
    return n;
}

// A fixture directory per test, removed afterwards.
class ReportTest : public ::testing::Test {
protected:
    void SetUp() override { fixture = test::write_report_fixture(test::make_temp_dir("report")); }
    void TearDown() override { fs::remove_all(fixture.dir); }
    test::ReportFixture fixture;
};

}  // namespace

TEST(Rgbe, RoundTripKeepsEveryChannelWithinOnePartIn256OfTheLargest) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> log_value(-12.0, 12.0);
    for (int i = 0; i < 2000; ++i) {
        Image pixel(1, 1, {"R", "G", "B"});
        for (float& v : pixel.pixels) v = static_cast<float>(std::exp(log_value(rng)));
        const std::vector<float>& rgb = pixel.pixels;
        const RgbeImage e = encode_rgbe(pixel, 1);
        float back[3];
        decode_rgbe(e.bytes.data(), back);
        const float largest = std::max({rgb[0], rgb[1], rgb[2]});
        // 8 mantissa bits below the shared exponent: truncation plus the +0.5 decode offset is at
        // most one unit of 2^(e-8), and 2^e <= 2 * largest.
        for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(back[c] - rgb[c]), largest / 128.0f) << rgb[c];
    }
}

TEST(Rgbe, NegativeAndNonFiniteValuesBecomeBlack) {
    Image pixel(1, 1, {"R", "G", "B"});
    pixel.pixels = {-1.0f, NAN, INFINITY};
    const RgbeImage e = encode_rgbe(pixel, 4);
    float back[3];
    decode_rgbe(e.bytes.data(), back);
    EXPECT_EQ(back[0], 0.0f);
    EXPECT_EQ(back[1], 0.0f);
    EXPECT_EQ(back[2], 0.0f);
}

TEST(Rgbe, LargeImagesAreBoxFilteredToTheCapKeepingTheMean) {
    Image image(1000, 10, {"B", "G", "R", "coverage"});  // channels are found by name
    for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = (i / 4) % 2 ? 1.0f : 0.0f;  // alternating columns
    const RgbeImage e = encode_rgbe(image, 512);
    EXPECT_EQ(e.width, 500);  // factor ceil(1000 / 512) = 2
    EXPECT_EQ(e.height, 5);
    float back[3];
    decode_rgbe(&e.bytes[4 * 123], back);
    EXPECT_NEAR(back[0], 0.5f, 0.5f / 128);  // each 2x2 box averages two black and two white pixels
}

TEST(Base64, MatchesTheRfc4648TestVectors) {
    const auto enc = [](const std::string& s) { return base64_encode(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()); };
    EXPECT_EQ(enc(""), "");
    EXPECT_EQ(enc("f"), "Zg==");
    EXPECT_EQ(enc("fo"), "Zm8=");
    EXPECT_EQ(enc("foo"), "Zm9v");
    EXPECT_EQ(enc("foob"), "Zm9vYg==");
    EXPECT_EQ(enc("fooba"), "Zm9vYmE=");
    EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
}

TEST_F(ReportTest, PageHoldsEveryMethodImageChartAndTable) {
    const std::string html = build_report(fixture.dir);
    for (const auto& m : fixture.methods) EXPECT_NE(html.find("<option>" + m + "</option>"), std::string::npos) << m;
    // A reference shared by two rows is embedded once.
    EXPECT_EQ(count(html, "\"rgbe\":"), static_cast<std::size_t>(fixture.hdr_images));
    EXPECT_EQ(count(html, "data:image/png;base64,"), static_cast<std::size_t>(fixture.rows));
    EXPECT_EQ(count(html, "class=\"row-detail\""), static_cast<std::size_t>(fixture.rows));
    EXPECT_EQ(count(html, "data:image/svg+xml;base64,"), 2u);
    // The charts' own text is inside their data URIs; their captions are on the page.
    for (const char* text : {">01_speed_accuracy<", ">02_error_budget<", "Error budget", "Fresnel fit",
                             "second refraction", "share_percent", ">power<", ">object<", "ssim", "p95", "raster_first_frame_ms",
                             "material.ior = 1.52"})
        EXPECT_NE(html.find(text), std::string::npos) << text;
}

TEST_F(ReportTest, PageFetchesNothingFromOutside) {
    const std::string html = build_report(fixture.dir);
    for (const char* fetch : {"src=\"http", "src='http", "href=\"http", "<link", "url(http", "@import", "src=\"//"})
        EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
}

TEST_F(ReportTest, EmbeddedImagesRespectTheSizeCap) {
    ReportOptions options;
    options.max_image_size = 16;
    const std::string html = build_report(fixture.dir, options);
    const int expected = (fixture.size + 2) / 3;  // factor ceil(48 / 16) = 3
    EXPECT_EQ(count(html, "\"h\":" + std::to_string(expected)), static_cast<std::size_t>(fixture.hdr_images));
}

TEST_F(ReportTest, CliWritesTheReportAndPrintsItsPath) {
    const auto r = test::run_glassbench({"report", fixture.dir});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string out = fixture.dir + "/report.html";
    EXPECT_EQ(r.out, out + "\n");
    EXPECT_NE(test::read_file(out).find("</html>"), std::string::npos);
}

TEST_F(ReportTest, AMissingImageIsBadInputAndNoReportIsWritten) {
    fs::remove(fixture.dir + "/" + fixture.images.back());
    const std::string out = fixture.dir + "/page.html";
    const auto r = test::run_glassbench({"report", fixture.dir, "-o", out});
    EXPECT_EQ(r.exit_code, 4);
    EXPECT_EQ(count(r.err, "\n"), 1u) << r.err;
    EXPECT_NE(r.err.find(fixture.images.back()), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
}

TEST_F(ReportTest, MalformedResultsAreBadInputNamingTheProblem) {
    const std::string results = fixture.dir + "/results.json";
    const std::pair<std::string, std::string> cases[] = {
        {"{\"rows\": [", "malformed JSON"},
        {"{\"spec\": {}}", "rows: must be an array"},
        {"{\"rows\": []}", "rows: is empty"},
        {"{\"rows\": [{\"images\": {}}]}", "rows[0].method"},
        {"{\"rows\": [{\"method\": \"m\", \"images\": {\"reference\": \"ref/x.exr\"}}]}", "rows[0].images.approx: is missing"},
        {"{\"rows\": [{\"method\": \"m\", \"stats\": 3, \"images\": {}}]}", "rows[0].stats: must be an object"},
    };
    for (const auto& [text, message] : cases) {
        test::write_file(results, text);
        try {
            build_report(fixture.dir);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
        }
    }
    // Without results.json the directory is the budget's it also holds; without either, no kind.
    fs::remove(results);
    EXPECT_EQ(report_kind(fixture.dir), ReportKind::budget);
    fs::remove(fixture.dir + "/budget.json");
    const auto r = test::run_glassbench({"report", fixture.dir});
    EXPECT_EQ(r.exit_code, 4);
    EXPECT_EQ(count(r.err, "\n"), 1u) << r.err;
    EXPECT_NE(r.err.find("holds none of results.json, compare.json, budget.json"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(fixture.dir + "/report.html"));
}

TEST_F(ReportTest, OptionalPartsMayBeAbsent) {
    fs::remove_all(fixture.dir + "/charts");
    fs::remove(fixture.dir + "/budget.json");
    fs::remove(fixture.dir + "/fit.json");
    const std::string html = build_report(fixture.dir);
    EXPECT_NE(html.find("No charts"), std::string::npos);
    EXPECT_EQ(html.find("data:image/svg+xml"), std::string::npos);
    EXPECT_EQ(html.find("Fresnel fit"), std::string::npos);
    EXPECT_EQ(count(html, "\"rgbe\":"), static_cast<std::size_t>(fixture.hdr_images));
}

// A chart is shown as an image, so markup in it never becomes part of the page.
TEST_F(ReportTest, ScriptInAChartDoesNotReachThePage) {
    test::write_file(fixture.dir + "/charts/00_hostile.svg",
                     "<svg xmlns=\"http://www.w3.org/2000/svg\"><script>window.injected = 1;</script></svg>");
    const std::string html = build_report(fixture.dir);
    EXPECT_EQ(html.find("window.injected"), std::string::npos);
    EXPECT_NE(html.find("alt=\"00_hostile\""), std::string::npos);
}

TEST_F(ReportTest, MalformedBudgetOrChartIsBadInput) {
    test::write_file(fixture.dir + "/budget.json", "{\"total\": ");
    EXPECT_THROW(build_report(fixture.dir), InputError);
    fs::remove(fixture.dir + "/budget.json");
    test::write_file(fixture.dir + "/charts/00_broken.svg", "<html>not a chart</html>");
    try {
        build_report(fixture.dir);
        FAIL() << "accepted a chart without <svg";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("00_broken.svg"), std::string::npos) << e.what();
    }
}

TEST_F(ReportTest, AnUnwritableOutputIsAnOutputError) {
    const auto r = test::run_glassbench({"report", fixture.dir, "-o", fixture.dir + "/no/such/dir/report.html"});
    EXPECT_EQ(r.exit_code, 5) << r.err;
}

// Rewrites row 0's heatmap_legend.map (the map's pixels at the PNG's top left) in results.json.
void set_heatmap_map_size(const std::string& dir, int w, int h) {
    nlohmann::json results = nlohmann::json::parse(test::read_file(dir + "/results.json"));
    results["rows"][0]["heatmap_legend"]["map"] = {w, h};
    test::write_file(dir + "/results.json", results.dump());
}

// The width and height from a PNG data URI's IHDR chunk (big-endian at bytes 16..23).
std::pair<int, int> png_size_at(const std::string& html, std::size_t at) {
    const std::string marker = "data:image/png;base64,";
    const std::string b64 = html.substr(at + marker.size(), 32);
    static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::vector<int> bytes;
    for (std::size_t i = 0; i + 3 < b64.size(); i += 4) {
        const auto v = [&](int k) { return static_cast<int>(alphabet.find(b64[i + k])); };
        const int n = (v(0) << 18) | (v(1) << 12) | (v(2) << 6) | v(3);
        bytes.insert(bytes.end(), {(n >> 16) & 255, (n >> 8) & 255, n & 255});
    }
    return {(bytes[16] << 24) | (bytes[17] << 16) | (bytes[18] << 8) | bytes[19],
            (bytes[20] << 24) | (bytes[21] << 16) | (bytes[22] << 8) | bytes[23]};
}

TEST_F(ReportTest, TheHeatmapIsEmbeddedWithoutItsLegendWhichThePageDrawsAsText) {
    // The fixture's heatmaps are 48^2 maps beside a PNG legend; the page embeds the map alone.
    const std::string html = build_report(fixture.dir);
    const auto at = html.find("data:image/png;base64,");
    ASSERT_NE(at, std::string::npos);
    EXPECT_EQ(png_size_at(html, at), std::make_pair(48, 48));
    EXPECT_NE(html.find("class=\\\"legend\\\""), std::string::npos);  // inside the page's JSON data
    EXPECT_NE(html.find("linear radiance"), std::string::npos);
    set_heatmap_map_size(fixture.dir, 4000, 48);  // wider than the PNG
    EXPECT_THROW(build_report(fixture.dir), InputError);
}

TEST_F(ReportTest, EachPointHasOneStatisticsTableOfRegionByMap) {
    const std::string html = build_report(fixture.dir);
    const auto first = html.find("<section class=\"row-detail\" data-row=\"0\"");
    const auto next = html.find("<section class=\"row-detail\" data-row=\"1\"");
    ASSERT_NE(first, std::string::npos);
    const std::string section = html.substr(first, next - first);
    std::size_t tables = 0;
    for (auto at = section.find("<table class=\"stats sortable\">"); at != std::string::npos; at = section.find("<table class=\"stats", at + 1)) ++tables;
    EXPECT_EQ(tables, 1u);
    // The fixture's stats: all.abs, all.ssim, object.abs, object.flip: four rows.
    std::size_t rows = 0;
    const auto body = section.find("<tbody>", section.find("<table class=\"stats"));
    for (auto at = section.find("<tr><th>", body); at != std::string::npos; at = section.find("<tr><th>", at + 1)) ++rows;
    EXPECT_EQ(rows, 4u);
}

TEST_F(ReportTest, LargeHeatmapsAreDownsampledToTheCap) {
    Image big(200, 100, {"R", "G", "B"});
    for (std::size_t i = 0; i < big.pixels.size(); ++i) big.pixels[i] = static_cast<float>(i % 7) / 7.0f;
    write_png(fixture.dir + "/points/00000/heatmap.png", big);
    set_heatmap_map_size(fixture.dir, 200, 100);  // the whole PNG is the map
    ReportOptions options;
    options.max_image_size = 32;
    const std::string html = build_report(fixture.dir, options);
    // The first heatmap's data URI starts with the PNG signature and IHDR chunk, whose width and
    // height are big-endian at bytes 16..23: factor ceil(200 / 32) = 7 gives 29 x 15 pixels.
    const std::string marker = "data:image/png;base64,";
    const auto at = html.find(marker);
    ASSERT_NE(at, std::string::npos);
    const std::uint8_t header[24] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                                     0, 0, 0, 29, 0, 0, 0, 15};
    EXPECT_EQ(html.substr(at + marker.size(), 32), base64_encode(header, 24));
}

TEST_F(ReportTest, NamesThatLookLikeMarkupStayText) {
    const std::string results = fixture.dir + "/results.json";
    std::string text = test::read_file(results);
    for (auto at = text.find("\"reflect\""); at != std::string::npos; at = text.find("\"reflect\"", at + 1))
        text.replace(at, 9, "\"re</script><!--flect\"");
    test::write_file(results, text);
    const std::string html = build_report(fixture.dir);
    // The data block's, the shared page_data.js's, the page script's own and the table sort's.
    EXPECT_EQ(count(html, "</script>"), 4u);
    EXPECT_EQ(html.find("<!--flect"), std::string::npos);
    EXPECT_NE(html.find("<option>re&lt;/script&gt;&lt;!--flect</option>"), std::string::npos);
}

TEST(LivePageLink, IsRelativeToTheReportsDirectoryAndPercentEncoded) {
    const std::string dir = test::make_temp_dir("report_live_link");
    fs::create_directories(dir + "/live view");
    test::write_file(dir + "/live view/live.html", "<html></html>");
    EXPECT_EQ(live_page_link(dir + "/live view/live.html", dir + "/report.html"), "live%20view/live.html");
    EXPECT_EQ(live_page_link(dir + "/live view/live.html", dir + "/sub/report.html"), "../live%20view/live.html");
    EXPECT_THROW(live_page_link(dir + "/live view/missing.html", dir + "/report.html"), InputError);
    EXPECT_THROW(live_page_link(dir + "/live view", dir + "/report.html"), InputError);  // a directory is not a page
    fs::remove_all(dir);
}

// The demo's layout (out/report.html beside out/live/live.html): the report links the live page
// by a relative URL that resolves, from the report's directory, to the page itself.
TEST_F(ReportTest, CliLinksTheLivePageRelativelyAndTheLinkResolves) {
    const fs::path out = fs::path(fixture.dir) / "out";
    fs::create_directories(out / "live");
    test::write_file((out / "live" / "live.html").string(), "<!DOCTYPE html><title>live</title>");
    const auto r = test::run_glassbench({"report", fixture.dir, "-o", (out / "report.html").string(), "--live",
                                         (out / "live" / "live.html").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string html = test::read_file((out / "report.html").string());
    const std::string marker = "<p id=\"live-link\"><a href=\"";
    const auto at = html.find(marker);
    ASSERT_NE(at, std::string::npos);
    const std::string href = html.substr(at + marker.size(), html.find('"', at + marker.size()) - at - marker.size());
    EXPECT_EQ(href, "live/live.html");
    EXPECT_TRUE(fs::path(href).is_relative()) << href;
    EXPECT_TRUE(fs::is_regular_file(out / href)) << href;
}

TEST_F(ReportTest, WithoutALivePageThereIsNoLiveLink) {
    EXPECT_EQ(build_report(fixture.dir).find("live-link"), std::string::npos);
    const std::string out = fixture.dir + "/page.html";
    const auto r = test::run_glassbench({"report", fixture.dir, "-o", out, "--live", fixture.dir + "/no/live.html"});
    EXPECT_EQ(r.exit_code, 4);
    EXPECT_EQ(r.err, "glassbench: error: " + fixture.dir + "/no/live.html: live page does not exist (write it with glassbench live)\n");
    EXPECT_FALSE(fs::exists(out));  // no report with a dead link
}

namespace {

// The text of the table row that starts with `start`, up to its </tr>; empty when there is none.
std::string table_row(const std::string& html, const std::string& start) {
    const auto at = html.find(start);
    return at == std::string::npos ? std::string() : html.substr(at, html.find("</tr>", at) - at);
}

// `glassbench compare` on the fixture's first reference and approximation, into DIR/compare.
std::string write_compare_dir(const test::ReportFixture& fixture) {
    const std::string out = fixture.dir + "/compare";
    const auto r = test::run_glassbench({"compare", fixture.dir + "/ref/ior1.33.exr", fixture.dir + "/points/00000/approx.exr", "-o", out});
    if (r.exit_code != 0) throw std::runtime_error("compare failed: " + r.err);
    return out;
}

}  // namespace

TEST_F(ReportTest, ACompareDirectoryShowsItsImagesLegendAndEveryStatisticOfCompareJson) {
    const std::string dir = write_compare_dir(fixture);
    ASSERT_EQ(report_kind(dir), ReportKind::compare);
    const nlohmann::json compare = nlohmann::json::parse(test::read_file(dir + "/compare.json"));
    ASSERT_TRUE(compare.contains("heatmap_legend"));
    const std::string html = build_report(dir);
    for (const char* section : {"<h2>Images</h2>", "<h2>PSNR and RMSE per region</h2>", "<h2>Inputs and options</h2>", "id=\"heatmap\""})
        EXPECT_NE(html.find(section), std::string::npos) << section;
    // Reference and test as HDR data, the heatmap as the bare map with its legend as text.
    EXPECT_EQ(count(html, "\"rgbe\":"), 2u);
    EXPECT_EQ(count(html, "data:image/png;base64,"), 1u);
    EXPECT_EQ(png_size_at(html, html.find("data:image/png;base64,")),
              std::make_pair(compare["heatmap_legend"]["map"][0].get<int>(), compare["heatmap_legend"]["map"][1].get<int>()));
    EXPECT_NE(html.find("class=\\\"legend\\\""), std::string::npos);
    for (const auto& tick : compare["heatmap_legend"]["ticks"])
        EXPECT_NE(html.find(">" + tick["label"].get<std::string>() + "\\u003c/text>"), std::string::npos) << tick;  // inside the page data
    // One sortable table, a row per region and map holding each number of compare.json exactly.
    EXPECT_EQ(count(html, "<table class=\"stats sortable\">"), 1u);
    std::size_t rows = 0;
    for (const auto& [region, r] : compare["regions"].items())
        for (const auto& [map, stats] : r["maps"].items()) {
            const std::string row = table_row(html, "<tr><th>" + region + "</th><th>" + map + "</th>");
            ASSERT_FALSE(row.empty()) << region << " " << map;
            ++rows;
            for (const auto& [stat, v] : stats.items())
                if (v.is_number()) EXPECT_NE(row.find("data-v=\"" + v.dump() + "\""), std::string::npos) << region << " " << map << " " << stat;
        }
    EXPECT_GT(rows, 0u);
    EXPECT_EQ(count(html.substr(0, html.find("<h2>PSNR")), "<tr><th>"), rows + 1);  // and the header row
}

TEST_F(ReportTest, ACompareDirectoryWhoseInputsAreGoneIsBadInputNamingThem) {
    const std::string dir = write_compare_dir(fixture);
    fs::remove(fixture.dir + "/points/00000/approx.exr");
    try {
        build_report(dir);
        FAIL() << "accepted a missing test image";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("compare.json: test.path: "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("approx.exr: image does not exist"), std::string::npos) << e.what();
    }
}

TEST(ReportBudget, ABudgetDirectoryShowsEveryStepFixChartAndOrderOfBudgetJson) {
    const std::string dir = test::make_temp_dir("report-budget");
    const nlohmann::json budget = nlohmann::json::parse(test::write_budget_fixture(dir));
    ASSERT_EQ(report_kind(dir), ReportKind::budget);
    const auto r = test::run_glassbench({"report", dir});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string html = test::read_file(dir + "/report.html");
    for (const char* section : {"<h2>Error budget</h2>", "<h3>Steps (click a column to sort)</h3>", "<h3>Residual</h3>",
                                "<h3>Fixes (click a column to sort)</h3>", "<h2>Charts</h2>",
                                "<h2>Orders of the reference</h2>", ">05_error_budget<", ">05_error_budget_fixes<"})
        EXPECT_NE(html.find(section), std::string::npos) << section;
    EXPECT_EQ(count(html, "data:image/svg+xml;base64,"), 2u);
    EXPECT_EQ(count(html, "<img class=\"order\""), budget["orders"].size());
    for (const auto& [name, file] : budget["orders"].items()) EXPECT_NE(html.find("alt=\"" + name + "\""), std::string::npos) << name;
    // Each step's and fix's numbers, exactly, in the row that names it.
    for (const char* key : {"steps", "fixes"})
        for (const auto& step : budget[key]) {
            const std::string row = table_row(html.substr(html.find(std::string("id=\"budget-") + key)), "<tr><td>" + step["step"].get<std::string>() + "</td>");
            ASSERT_FALSE(row.empty()) << step;
            for (const char* field : {"error", "removed", "share_percent"})
                if (step[field].is_number()) EXPECT_NE(row.find("data-v=\"" + step[field].dump() + "\""), std::string::npos) << field << " " << step;
            if (step.contains("based_on")) EXPECT_NE(row.find("<td>" + step["based_on"].get<std::string>() + "</td>"), std::string::npos);
        }
    // Static but for the one script every report page sorts its tables with.
    EXPECT_EQ(count(html, "<script"), 1u);
    EXPECT_EQ(count(html, "<table class=\"budget sortable\""), 2u);
    EXPECT_EQ(html.find("<h2>Spectral reference</h2>"), std::string::npos);  // no step has a spectral truth
    fs::remove(dir + "/" + budget["orders"]["TT"].get<std::string>());
    const auto missing = test::run_glassbench({"report", dir, "-o", dir + "/page.html"});
    EXPECT_EQ(missing.exit_code, 4);
    EXPECT_NE(missing.err.find("budget.json: orders.TT: "), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(dir + "/page.html"));
    fs::remove_all(dir);
}

// The rung "three wavelengths -> spectrum": its spectral reference, named as such, beside the
// three-wavelength truth of the step before it and the rung's approximation.
TEST(ReportBudget, ASpectralStepShowsItsReferenceLabelledBesideTheRgbTruthAndTheApproximation) {
    const std::string dir = test::make_temp_dir("report-budget-spectral");
    const nlohmann::json budget = nlohmann::json::parse(test::write_budget_fixture(dir, 32));
    const std::string html = build_report(dir);
    const auto at = html.find("<h2>Spectral reference</h2>");
    ASSERT_NE(at, std::string::npos);
    const std::string section = html.substr(at, html.find("<h2>Charts</h2>") - at);
    EXPECT_NE(section.find("<h3>three wavelengths -&gt; spectrum (32 wavelengths)</h3>"), std::string::npos) << section.substr(0, 300);
    for (const char* caption : {"<figcaption>spectral reference, 32 wavelengths</figcaption>",
                                "<figcaption>RGB reference (three wavelengths), the truth of per-channel paths</figcaption>",
                                "<figcaption>approximation: sphere-exact</figcaption>"})
        EXPECT_EQ(count(section, caption), 1u) << caption;
    // Three images, each at a whole number of screen pixels per image pixel (the fixture's 48²).
    EXPECT_EQ(count(section, "<img class=\"order\""), 3u);
    for (auto w = section.find("width=\""); w != std::string::npos; w = section.find("width=\"", w + 1)) {
        const int width = std::stoi(section.substr(w + 7));
        EXPECT_EQ(width % 48, 0) << width;
        EXPECT_GE(width, 48);
    }
    EXPECT_EQ(count(section, "data:image/png;base64,"), 3u);
    // A spectral step's image that is gone is bad input naming the step and the field.
    fs::remove(dir + "/budget/ref/spectral.exr");
    try {
        build_report(dir);
        FAIL() << "accepted a missing spectral reference";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("budget.json: steps[4].images.reference: "), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
}

TEST_F(ReportTest, ASpectralTruthIsNamedBesideItsPointsReference) {
    nlohmann::json results = nlohmann::json::parse(test::read_file(fixture.dir + "/results.json"));
    results["rows"][3]["truth"] = {{"spp", 16}, {"spectral", 16}};
    for (int k = 0; k < 3; ++k) results["rows"][k]["truth"] = {{"spp", 16}, {"spectral", 0}};
    test::write_file(fixture.dir + "/results.json", results.dump());
    const std::string html = build_report(fixture.dir);
    // In the point's details (static HTML) and as the page data's caption of that row alone.
    const std::string line = "<p class=\"reference-kind\">Reference: spectral reference, 16 wavelengths</p>";
    EXPECT_EQ(count(html, line), 1u);
    const auto detail = html.find("<section class=\"row-detail\" data-row=\"3\"");
    ASSERT_NE(detail, std::string::npos);
    EXPECT_LT(detail, html.find(line));
    EXPECT_EQ(count(html, "\"reference_label\":\"spectral reference, 16 wavelengths\""), 1u);
    EXPECT_EQ(count(html, "\"reference_label\":null"), 3u);
    results["rows"][3]["truth"]["spectral"] = "sixteen";
    test::write_file(fixture.dir + "/results.json", results.dump());
    try {
        build_report(fixture.dir);
        FAIL() << "accepted a truth.spectral that is not a number";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("rows[3].truth.spectral: must be an integer"), std::string::npos) << e.what();
    }
}

// compare.json's input paths are relative to its own directory, so the report finds them from
// any working directory, and a tree holding the inputs and the comparison can move as a whole.
TEST_F(ReportTest, ACompareRunInOneDirectoryIsReportedFromAnotherAndAfterTheTreeMoves) {
    const std::string binary = GLASSBENCH_BINARY;
    // compare in the fixture's directory, on relative paths (coreutils env -C: no shell involved).
    const auto compared = test::run_program("/usr/bin/env", {"-C", fixture.dir, binary, "compare", "ref/ior1.33.exr",
                                                             "points/00000/approx.exr", "-o", "compare"});
    ASSERT_EQ(compared.exit_code, 0) << compared.err;
    const nlohmann::json compare = nlohmann::json::parse(test::read_file(fixture.dir + "/compare/compare.json"));
    EXPECT_EQ(compare["reference"]["path"], "../ref/ior1.33.exr");
    EXPECT_EQ(compare["test"]["path"], "../points/00000/approx.exr");
    // report from another directory, on a relative DIR.
    const std::string elsewhere = fixture.dir + "/elsewhere";
    fs::create_directories(elsewhere);
    const auto reported = test::run_program("/usr/bin/env", {"-C", elsewhere, binary, "report", "../compare"});
    ASSERT_EQ(reported.exit_code, 0) << reported.err;
    EXPECT_EQ(count(test::read_file(fixture.dir + "/compare/report.html"), "\"rgbe\":"), 2u);
    // The whole tree moved: the relative paths still lead to the inputs.
    const std::string moved = fixture.dir + "-moved";
    fs::rename(fixture.dir, moved);
    std::string html;
    EXPECT_NO_THROW(html = build_report(moved + "/compare"));
    EXPECT_EQ(count(html, "\"rgbe\":"), 2u);
    fs::rename(moved, fixture.dir);
}

// A comparison whose reference was traced spectrally (`glassbench reference --spectral N` writes
// it into the EXR's provenance, which compare.json carries) is captioned as such.
TEST_F(ReportTest, ACompareOfASpectralReferenceCaptionsItFromItsProvenance) {
    const std::string dir = write_compare_dir(fixture);
    Scene scene;
    scene.reference.spectral = 8;
    nlohmann::json compare = nlohmann::json::parse(test::read_file(dir + "/compare.json"));
    for (const auto& [key, value] : reference_provenance(scene, 64)) compare["reference"]["provenance"][key] = value;
    test::write_file(dir + "/compare.json", compare.dump());
    EXPECT_EQ(count(build_report(dir), "<p class=\"reference-kind\">Reference: spectral reference, 8 wavelengths</p>"), 1u);
    scene.reference.spectral = 0;  // an RGB reference's provenance has no "spectral"
    compare["reference"]["provenance"] = nlohmann::json::object();
    for (const auto& [key, value] : reference_provenance(scene, 64)) compare["reference"]["provenance"][key] = value;
    test::write_file(dir + "/compare.json", compare.dump());
    EXPECT_EQ(build_report(dir).find("reference-kind"), std::string::npos);
}
