// The shipped tessellation sweep (assets/sweeps/tessellation.json) rendered for real at a small size:
// the mesh sphere's error against the reference falls with the triangle count towards the analytic
// silhouette's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "glassbench/experiments/sweep.h"
#include "glassbench/experiments/sweep_charts.h"
#include "glassbench/experiments/sweep_spec.h"
#include "run_binary.h"

using namespace glassbench;
namespace fs = std::filesystem;

TEST(TessellationSweep, MeshErrorFallsWithTrianglesTowardsTheAnalyticSilhouettes) {
    SweepSpec spec = load_sweep_spec(std::string(GLASSBENCH_SOURCE_DIR) + "/assets/sweeps/tessellation.json");
    // 32 pixels, 4-spp truth, 64-texel faces: milliseconds per point; the trend is the spec's own.
    spec.base_scene["camera"]["width"] = spec.base_scene["camera"]["height"] = 32;
    spec.base_scene["environment"]["face_size"] = 64;
    spec.truth = {{"spp", 4}};
    std::vector<SweepPoint> points;
    for (auto& p : sweep_points(spec))
        if (p.scene.raster.method == "sphere-exact") points.push_back(std::move(p));
    ASSERT_EQ(points.size(), 7u);
    const std::string dir = test::make_temp_dir("tessellation_sweep");
    EvaluationSettings settings;
    settings.raster_frames = 1;
    const auto rows = evaluate_points(points, dir, settings);
    fs::remove_all(dir);
    double analytic = NAN;
    std::map<long long, double> mesh;  // triangles -> error
    for (const auto& row : rows) {
        if (row["scene"]["geometry"] == "analytic") analytic = sweep_error(row);
        else mesh[row["scene"]["triangles"].get<long long>()] = sweep_error(row);
    }
    ASSERT_TRUE(std::isfinite(analytic));
    ASSERT_EQ(mesh.size(), 6u);
    // Measured: 0.321, 0.134, 0.0874, 0.0834, 0.0833, 0.0831 for 24 ... 36480 triangles against
    // 0.0831 analytic. Facets of the 6-segment mesh bend the refraction visibly (error 3.9x the
    // analytic's); every refinement must close the gap, and the finest mesh (dozens of triangles
    // per pixel) must be within 1% of the analytic silhouette (measured 0.1%).
    EXPECT_GT(mesh.begin()->second, 2.0 * analytic);
    double gap = INFINITY;
    for (const auto& [triangles, e] : mesh) {
        EXPECT_LT(std::abs(e - analytic), gap) << triangles << " triangles";
        gap = std::abs(e - analytic);
    }
    EXPECT_LT(gap, 0.01 * analytic);
}

// A parameter only some rows set (the tessellation of mesh points, absent from the analytic one)
// leaves the other rows' cells empty.
TEST(SweepCsv, AParameterARowDoesNotSetIsAnEmptyCell) {
    const nlohmann::ordered_json stats{{"object", {{"pixels", 10}, {"abs", {{"mean", 0.5}}}}}};
    const nlohmann::ordered_json results{
        {"rows",
         {{{"index", 0}, {"params", {{"raster.geometry", "analytic"}}}, {"method", "fresnel"}, {"stats", stats}},
          {{"index", 1}, {"params", {{"raster.geometry", "mesh"}, {"sphere.tessellation.segments", 6}}}, {"method", "fresnel"},
           {"timings", {{"raster_ms", 2.5}}}, {"stats", stats}}}}};
    const std::string csv = results_csv(results);
    EXPECT_EQ(csv.substr(0, csv.find('\n')).rfind("index,raster.geometry,sphere.tessellation.segments,method,raster_ms,", 0), 0u) << csv;
    EXPECT_NE(csv.find("\n0,analytic,,fresnel,,,,,,,,object,10,0.5,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\n1,mesh,6,fresnel,2.5,,,,,,,object,10,0.5,"), std::string::npos) << csv;
}
