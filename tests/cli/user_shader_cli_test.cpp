// The user's own shader (raster.shader, method "shader") through every command that takes a
// method name, end to end through the binary: the docs' example (assets/shaders/fresnel.glsl) is
// the seed's fresnel bit for bit, so wherever a command measures it, its numbers are fresnel's
// exactly (docs/raster.md "Your own shader").
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "run_binary.h"

using namespace glassbench::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kShader = std::string(GLASSBENCH_SOURCE_DIR) + "/assets/shaders/fresnel.glsl";

// A 16x16 glass scene under the procedural sky that names the docs' shader.
json small_scene() {
    return {{"environment", {{"procedural", "sky"}, {"face_size", 16}}},
            {"camera", {{"width", 16}, {"height", 16}}},
            {"material", {{"kind", "glass"}, {"ior", 1.5}}},
            {"raster", {{"shader", kShader}}}};
}

// A row's params without its method: the point a shader row and a fresnel row share.
std::string point_of(json params) {
    params.erase("raster.method");
    return params.dump();
}

// Per method, the rows' object errors keyed by the point's other params.
std::map<std::string, std::map<std::string, json>> errors_by_method(const json& rows) {
    std::map<std::string, std::map<std::string, json>> out;
    for (const auto& row : rows) out[row.at("method").get<std::string>()][point_of(row.at("params"))] = row.at("stats");
    return out;
}

}  // namespace

TEST(UserShaderCli, SweepMeasuresTheDocsShaderExactlyAsTheSeedsFresnel) {
    const std::string dir = make_temp_dir("shader_sweep");
    const json spec = {{"scene", small_scene()},
                       {"truth", {{"spp", 1}}},
                       {"raster_frames", 1},
                       {"axes", {{{"path", "raster.method"}, {"values", {"shader", "fresnel"}}},
                                 {{"path", "material.ior"}, {"values", {1.2, 1.6}}}}}};
    write_file(dir + "/spec.json", spec.dump());
    const RunResult r = run_glassbench({"sweep", dir + "/spec.json", "-o", dir + "/out"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json results = json::parse(read_file(dir + "/out/results.json"));
    auto by = errors_by_method(results.at("rows"));
    ASSERT_EQ(by["shader"].size(), 2u);
    for (const auto& [point, stats] : by["shader"]) EXPECT_EQ(stats, by["fresnel"].at(point)) << point;  // bitwise images: equal statistics

    // The report of that sweep lists the shader's rows under its method name.
    const RunResult report = run_glassbench({"report", dir + "/out"});
    ASSERT_EQ(report.exit_code, 0) << report.err;
    const std::string html = read_file(dir + "/out/report.html");
    EXPECT_NE(html.find(">shader<"), std::string::npos) << "the report names no row of method shader";
    fs::remove_all(dir);
}

TEST(UserShaderCli, StabilityFindsTheDocsShaderBreakingWhereTheSeedsFresnelBreaks) {
    const std::string dir = make_temp_dir("shader_stability");
    write_file(dir + "/scene.json", small_scene().dump());
    // Two indices (one a bubble), one tessellation, one distance, offset and gap, and the shapes.
    const RunResult r = run_glassbench({"stability", "--scene", dir + "/scene.json", "-o", dir + "/out", "--method", "shader",
                                        "--method", "fresnel", "--ior", "0.8", "1.5", "--segments", "12", "--no-grazing",
                                        "--distance", "5", "--offset", "1", "--gap", "0.5", "--spp", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json stability = json::parse(read_file(dir + "/out/stability.json"));
    std::map<std::string, std::map<std::string, json>> fails;
    for (const auto& p : stability.at("points"))
        fails[p.at("method").get<std::string>()][p.at("axis").dump() + " " + p.at("value").dump()] = p.at("fails");
    ASSERT_EQ(fails["shader"].size(), fails["fresnel"].size());
    ASSERT_GE(fails["shader"].size(), 10u);  // 2 ior + 1 tessellation + 2 distance + 2 offset + 2 gap + 3 shapes
    for (const auto& [point, why] : fails["shader"]) EXPECT_EQ(why, fails["fresnel"].at(point)) << point;
    EXPECT_EQ(stability.at("summary").at("shader"), stability.at("summary").at("fresnel"));
    const json results = json::parse(read_file(dir + "/out/results.json"));
    auto by = errors_by_method(results.at("rows"));
    for (const auto& [point, stats] : by["shader"]) EXPECT_EQ(stats, by["fresnel"].at(point)) << point;
    fs::remove_all(dir);
}
