// Progress bars on stderr (docs/cli.md, "Progress"): the experiments show each environment
// conversion they run and their points when stderr is a terminal (a pseudo-terminal here), and
// nothing when it is a file or with --quiet.
#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "run_binary.h"

using namespace glassbench::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
    return n;
}

// A bar that reached its end: "LABEL [###...###] 100%" (progress_bar's drawing).
std::string finished_bar(const std::string& label) { return label + " [" + std::string(30, '#') + "] 100%"; }

// Two raster points on each of two procedural environments: two conversions, four points.
std::string two_environment_spec(const std::string& dir) {
    const json spec = {{"scene", {{"camera", {{"width", 16}, {"height", 16}}}, {"environment", {{"face_size", 32}}}}},
                       {"truth", {{"spp", 1}}},
                       {"raster_frames", 1},
                       {"axes", {{{"path", "environment.procedural"}, {"values", {"sky", "direction"}}},
                                 {{"path", "material.ior"}, {"values", {1.3, 1.5}}}}}};
    write_file(dir + "/spec.json", spec.dump());
    return dir + "/spec.json";
}

}  // namespace

// The sweep converts each environment's cube map itself, before the first point that samples it:
// one finished "environment" bar per environment, and the points' bar to its end.
TEST(ProgressCli, SweepOnATerminalShowsEachEnvironmentConversionAndItsPoints) {
    const std::string dir = make_temp_dir("progress");
    const RunResult r = run_glassbench_on_terminal({"sweep", two_environment_spec(dir), "-o", dir + "/out"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(count(r.err, finished_bar("environment")), 2u) << r.err;
    EXPECT_EQ(count(r.err, finished_bar("sweep")), 1u) << r.err;
    // The conversion comes before the first point is done.
    EXPECT_LT(r.err.find("environment ["), r.err.find("sweep [")) << r.err;
    EXPECT_EQ(r.out, dir + "/out/results.json (4 points)\n");
    fs::remove_all(dir);
}

TEST(ProgressCli, SweepWithoutATerminalOrWithQuietShowsNoBar) {
    const std::string dir = make_temp_dir("progress");
    const std::string spec = two_environment_spec(dir);
    const RunResult file = run_glassbench({"sweep", spec, "-o", dir + "/a"});
    ASSERT_EQ(file.exit_code, 0) << file.err;
    EXPECT_EQ(file.err.find('['), std::string::npos) << file.err;
    const RunResult quiet = run_glassbench_on_terminal({"--quiet", "sweep", spec, "-o", dir + "/b"});
    ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
    EXPECT_EQ(quiet.err.find('['), std::string::npos) << quiet.err;
    fs::remove_all(dir);
}

// budget and stability evaluate their points as a sweep does, with the same bars.
TEST(ProgressCli, BudgetAndStabilityOnATerminalShowTheConversionAndTheirPoints) {
    const std::string dir = make_temp_dir("progress");
    write_file(dir + "/scene.json", R"({"camera": {"width": 16, "height": 16}, "environment": {"face_size": 32}})");
    const RunResult budget = run_glassbench_on_terminal(
        {"budget", "--scene", dir + "/scene.json", "-o", dir + "/budget", "--spp", "1", "--frames", "1", "--spectral", "0"});
    ASSERT_EQ(budget.exit_code, 0) << budget.err;
    EXPECT_EQ(count(budget.err, finished_bar("environment")), 1u) << budget.err;
    EXPECT_EQ(count(budget.err, finished_bar("budget")), 1u) << budget.err;
    const RunResult stability = run_glassbench_on_terminal(
        {"stability", "--scene", dir + "/scene.json", "-o", dir + "/stability", "--size", "16", "--spp", "1", "--method", "fresnel",
         "--ior", "1.5", "--segments", "12", "--no-grazing", "--distance", "3", "--offset", "1", "--gap", "1", "--no-shapes"});
    ASSERT_EQ(stability.exit_code, 0) << stability.err;
    EXPECT_GE(count(stability.err, finished_bar("environment")), 1u) << stability.err;
    EXPECT_EQ(count(stability.err, finished_bar("stability")), 1u) << stability.err;
    fs::remove_all(dir);
}

// live converts the scene's environment and each --env image into the page's cube maps, one bar
// each, before its references.
TEST(ProgressCli, LiveOnATerminalShowsEachEnvironmentConversion) {
    const std::string dir = make_temp_dir("progress");
    write_file(dir + "/scene.json", R"({"environment": {"procedural": "sky"}})");
    const std::string extra = std::string(GLASSBENCH_SOURCE_DIR) + "/assets/env/courtyard.exr";
    const RunResult r = run_glassbench_on_terminal({"live", "--scene", dir + "/scene.json", "-o", dir + "/live", "--size", "16",
                                                    "--face-size", "16", "--ior-grid", "1.3", "--env", extra});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(count(r.err, finished_bar("environment")), 2u) << r.err;
    EXPECT_EQ(count(r.err, finished_bar("references")), 1u) << r.err;
    EXPECT_LT(r.err.find("environment ["), r.err.find("references [")) << r.err;
    fs::remove_all(dir);
}
