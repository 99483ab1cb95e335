#include <gtest/gtest.h>

#include <filesystem>
#include <random>

// pugixml as OpenImageIO ships it, compiled header-only into this test (OIIO does not export it).
#define PUGIXML_HEADER_ONLY
#include <OpenImageIO/detail/pugixml/pugixml.hpp>

#include "glassbench/experiments/charts.h"
#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "run_binary.h"

using namespace glassbench;
namespace fs = std::filesystem;

namespace {

bool dominates(const ChartPoint& a, const ChartPoint& b) {
    return a.x <= b.x && a.y <= b.y && (a.x < b.x || a.y < b.y);
}

// Every <text> element's content under the SVG root, concatenated.
std::string svg_text(const pugi::xml_node& node) {
    std::string out;
    for (const auto& child : node.children()) {
        if (child.type() == pugi::node_pcdata) out += std::string(child.value()) + "\n";
        out += svg_text(child);
    }
    return out;
}

}  // namespace

TEST(ParetoFront, KeepsExactlyTheNonDominatedPointsSortedByTime) {
    const std::vector<ChartPoint> points = {{1, 5}, {2, 3}, {3, 4}, {4, 1}, {5, 1}, {2, 3}, {0.5, 9}, {NAN, 0}};
    // {3,4} is dominated by {2,3}; {5,1} by {4,1}; the second {2,3} is a copy; NaN is ignored.
    EXPECT_EQ(pareto_front(points), (std::vector<std::size_t>{6, 0, 1, 3}));
}

TEST(ParetoFront, MatchesABruteForceDominanceCheckOnRandomPoints) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> coord(0, 20);  // small integer range: many ties and copies
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<ChartPoint> points(40);
        for (auto& p : points) p = {static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
        const auto front = pareto_front(points);
        std::vector<std::size_t> expected;
        for (std::size_t i = 0; i < points.size(); ++i) {
            bool keep = true;
            for (std::size_t j = 0; j < points.size() && keep; ++j)
                keep = !dominates(points[j], points[i]) &&
                       !(j < i && points[j].x == points[i].x && points[j].y == points[i].y);
            if (keep) expected.push_back(i);
        }
        std::sort(expected.begin(), expected.end(), [&](auto a, auto b) { return points[a].x < points[b].x; });
        EXPECT_EQ(front, expected) << "trial " << trial;
    }
}

TEST(Charts, TheTimingAxisNamesTheRendererFromOpenglVersionAndSaysCpuForMesaSoftware) {
    EXPECT_EQ(timing_device_label("4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"),
              "raster on llvmpipe (LLVM 15.0.6, 256 bits), on the CPU");
    EXPECT_EQ(timing_device_label("4.6.0 NVIDIA 535.1, NVIDIA GeForce RTX 3060/PCIe/SSE2"), "raster on NVIDIA GeForce RTX 3060/PCIe/SSE2");
    EXPECT_EQ(timing_device_label(""), "device not recorded");
}

TEST(Charts, ShadedRangeLabelsSitOnStaggeredRowsSoNeighboursCannotOverlap) {
    const std::string dir = test::make_temp_dir("charts-shaded");
    Chart chart = error_vs_ior_chart({{"fresnel", {{0.8, 0.1}, {1.0, 0.01}, {1.2, 0.1}}, true}},
                                     {{0.85, 0.9, "fresnel, refract fail"}, {0.95, 1.05, "refract fail"}}, "e");
    const ChartFiles files = write_chart(chart, dir + "/ior");
    const std::string script = test::read_file(files.script);
    EXPECT_NE(script.find("'fresnel, refract fail' at 0.875, graph 0.96"), std::string::npos) << script;
    EXPECT_NE(script.find("'refract fail' at 1, graph 0.9"), std::string::npos) << script;
    fs::remove_all(dir);
}

// A label centred on a range at the plot's edge would run off the canvas (error-vs-IOR's failing
// bubble indices at its left end, its high indices at its right): those start at the range's
// start or end at its end instead.
TEST(Charts, ShadedRangeLabelsAtTheDataEndsStayInsideThePlot) {
    const std::string dir = test::make_temp_dir("charts-shaded-ends");
    Chart chart = error_vs_ior_chart({{"fresnel", {{0.9, 0.1}, {1.2, 0.01}, {1.52, 0.1}, {2.0, 0.1}}, true}},
                                     {{0.9, 1.05, "fresnel fails"}, {1.36, 2.0, "refract fails"}, {1.1, 1.3, "x"}}, "e");
    const std::string script = test::read_file(write_chart(chart, dir + "/ior").script);
    EXPECT_NE(script.find("'fresnel fails' at 0.9, graph 0.96 left"), std::string::npos) << script;
    EXPECT_NE(script.find("'refract fails' at 2, graph 0.9 right"), std::string::npos) << script;
    EXPECT_NE(script.find("'x' at 1.2, graph 0.84 center"), std::string::npos) << script;
    fs::remove_all(dir);
}

TEST(Charts, GnuplotWritesAnSvgWithEverySeriesTitleAndAPng) {
    const std::string dir = test::make_temp_dir("charts");
    Chart chart = speed_accuracy_chart({{"fresnel_exact", {{2, 0.01}, {4, 0.005}}, false},
                                        {"reference", {{100, 0.002}, {400, 0.001}}, true}},
                                       "mean abs error");
    chart.options.shaded.push_back({1.5, 3, "fails here"});
    const ChartFiles files = write_chart(chart, dir + "/speed");
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file(files.svg.c_str())) << "not well-formed XML: " << files.svg;
    const pugi::xml_node root = doc.document_element();
    EXPECT_STREQ(root.name(), "svg");
    const std::string text = svg_text(root);
    for (const char* title : {"fresnel_exact", "reference", "Pareto front", "Speed vs accuracy", "fails here", "mean abs error"})
        EXPECT_NE(text.find(title), std::string::npos) << title;
    const Image png = read_image(files.png);
    EXPECT_EQ(png.width, chart.options.width);
    // Three legend entries (two series and the Pareto front) in two rows below the plot.
    EXPECT_EQ(png.height, chart.options.height + 2 * kKeyRowHeight);
    // The time axis names the device the raster was timed on (none recorded here).
    EXPECT_NE(text.find("device not recorded"), std::string::npos);
    // The script and data are kept for re-plotting, and nothing temporary is left behind.
    EXPECT_NE(test::read_file(files.script).find("data_file = 'speed.dat'"), std::string::npos);
    EXPECT_NE(test::read_file(files.data).find("0.005"), std::string::npos);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 4);
    // The legend below the plot, never beside it: the key takes height, the plot keeps the width.
    EXPECT_NE(test::read_file(files.script).find("set key outside below"), std::string::npos);
    fs::remove_all(dir);
}

TEST(Charts, TheKeptScriptReplotsInItsDirectory) {
    const std::string dir = test::make_temp_dir("replot");
    const ChartFiles files = write_chart(convergence_chart({{"reference", {{1, 0.1}, {4, 0.05}, {16, 0.025}}, true}},
                                                           ReferenceSlope{-0.5, 1, 0.1, "slope -1/2"}, "rmse"),
                                         dir + "/conv");
    fs::remove(files.svg);
    fs::remove(files.png);
    fs::current_path(dir);
    const auto r = test::run_program("/usr/bin/gnuplot", {"conv.gp"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(files.svg));
    EXPECT_TRUE(fs::exists(files.png));
    EXPECT_NE(test::read_file(files.svg).find("slope -1/2"), std::string::npos);
    fs::current_path(fs::temp_directory_path());
    fs::remove_all(dir);
}

TEST(Charts, BarChartShowsEveryStepLabel) {
    const std::string dir = test::make_temp_dir("bars");
    const ChartFiles files =
        write_bar_chart(error_budget_chart({{"seed Fresnel", 60}, {"second \"refraction\"", 25}, {"bounces", 15}}), dir + "/budget");
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_file(files.svg.c_str()));
    const std::string text = svg_text(doc.document_element());
    for (const char* label : {"seed Fresnel", "second 'refraction'", "bounces", "Error budget"})
        EXPECT_NE(text.find(label), std::string::npos) << label;
    // The axis starts at zero (a tick labelled " 0"), not at the smallest bar's 15.
    EXPECT_NE(("\n" + text).find("\n 0\n"), std::string::npos) << text;
    fs::remove_all(dir);
}

TEST(Charts, MissingGnuplotIsABackendErrorAndWritesNothing) {
    const std::string dir = test::make_temp_dir("nognuplot");
    const Chart chart = tessellation_chart({{"mesh", {{100, 0.1}, {1000, 0.01}}, true}}, "rmse");
    try {
        write_chart(chart, dir + "/tess", ChartBackend{dir + "/no-such-gnuplot"});
        FAIL() << "expected BackendError";
    } catch (const BackendError& e) {
        EXPECT_NE(std::string(e.what()).find("gnuplot"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}

TEST(Charts, AFailingGnuplotIsABackendErrorAndWritesNothing) {
    const std::string dir = test::make_temp_dir("badgnuplot");
    const Chart chart = error_vs_ior_chart({{"fresnel", {{1.1, 0.1}, {1.5, 0.2}}, true}}, {}, "rmse");
    EXPECT_THROW(write_chart(chart, dir + "/ior", ChartBackend{"false"}), BackendError);
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}

TEST(Charts, MalformedChartsAreRejectedBeforeGnuplotRuns) {
    const std::string dir = test::make_temp_dir("badchart");
    EXPECT_THROW(write_chart(Chart{}, dir + "/empty"), InputError);
    Chart log_only_negative = speed_accuracy_chart({{"m", {{-1, 0.1}, {2, -0.5}}, true}}, "e");
    EXPECT_THROW(write_chart(log_only_negative, dir + "/neg"), InputError);
    Chart bad_range = error_vs_ior_chart({{"m", {{1, 1}}, true}}, {{2, 1, "backwards"}}, "e");
    EXPECT_THROW(write_chart(bad_range, dir + "/range"), InputError);
    EXPECT_THROW(write_bar_chart(BarChart{}, dir + "/bars"), InputError);
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}

TEST(Charts, SeriesFromRowsGroupByMethodAndSortByX) {
    const auto rows = nlohmann::json::parse(R"([
      {"method": "fresnel", "params": {"material.ior": 1.5}, "stats": {"object": {"abs": {"mean": 0.2}}}},
      {"method": "reflect", "params": {"material.ior": 1.3}, "stats": {"object": {"abs": {"mean": 0.5}}}},
      {"method": "fresnel", "params": {"material.ior": 1.1}, "stats": {"object": {"abs": {"mean": 0.1}}}},
      {"method": "fresnel", "params": {"material.ior": 1.2}}
    ])");
    const auto series = series_from_rows(rows, "/params/material.ior", "/stats/object/abs/mean");
    ASSERT_EQ(series.size(), 2u);
    EXPECT_EQ(series[0].title, "fresnel");
    ASSERT_EQ(series[0].points.size(), 2u);  // the row without stats is left out
    EXPECT_EQ(series[0].points[0].x, 1.1);
    EXPECT_EQ(series[0].points[1].y, 0.2);
    EXPECT_EQ(series[1].title, "reflect");
    const auto bad = nlohmann::json::parse(R"([{"method": "m", "timings": {"raster_ms": "slow"}, "e": 1}])");
    EXPECT_THROW(series_from_rows(bad, "/timings/raster_ms", "/e"), InputError);
    EXPECT_THROW(series_from_rows(bad, "timings.raster_ms", "/e"), InputError);
}

TEST(Charts, FailureRangesCoverFailingRunsUpToHalfwayToPassingNeighbours) {
    const auto ranges = failure_ranges({{1.4, false}, {0.8, true}, {0.9, true}, {1.0, false}, {2.0, true}, {2.4, true}}, "NaN");
    ASSERT_EQ(ranges.size(), 2u);
    EXPECT_DOUBLE_EQ(ranges[0].x_min, 0.8);   // the first sample: the run starts at it
    EXPECT_DOUBLE_EQ(ranges[0].x_max, 0.95);  // halfway to the passing 1.0
    EXPECT_DOUBLE_EQ(ranges[1].x_min, 1.7);   // halfway from the passing 1.4
    EXPECT_DOUBLE_EQ(ranges[1].x_max, 2.4);
    EXPECT_EQ(ranges[1].label, "NaN");
    const auto log_ranges = failure_ranges({{1, false}, {100, true}}, "x", true);
    ASSERT_EQ(log_ranges.size(), 1u);
    EXPECT_DOUBLE_EQ(log_ranges[0].x_min, 10.0);  // geometric midpoint on a log axis
    EXPECT_TRUE(failure_ranges({{1.0, true}}, "lone").empty());
}
