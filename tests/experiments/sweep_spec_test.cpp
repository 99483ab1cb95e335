#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <unistd.h>

#include <glm/geometric.hpp>

#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "glassbench/experiments/sweep_spec.h"

using namespace glassbench;
using nlohmann::json;

namespace {

SweepSpec spec_of(const std::string& text) { return parse_sweep_spec(json::parse(text), "sweep.json", "."); }

const char* kTwoAxes = R"({
  "scene": {"camera": {"width": 16, "height": 16}},
  "axes": [{"path": "raster.method", "values": ["reflect", "refract", "fresnel"]},
           {"path": "material.ior", "values": [0.8, 1.33]}]
})";

}  // namespace

TEST(SweepSpec, PointsAreTheCartesianProductWithTheFirstAxisSlowest) {
    const auto points = sweep_points(spec_of(kTwoAxes));
    ASSERT_EQ(points.size(), 6u);
    EXPECT_EQ(points[0].params["raster.method"], "reflect");
    EXPECT_EQ(points[0].params["material.ior"], 0.8);
    EXPECT_EQ(points[1].params["material.ior"], 1.33);
    EXPECT_EQ(points[5].params["raster.method"], "fresnel");
    EXPECT_EQ(points[5].scene.material().ior, 1.33);
    EXPECT_EQ(points[5].scene.raster.method, "fresnel");
    EXPECT_EQ(points[5].scene.camera.width, 16);  // the base scene is kept under the axes
    for (std::size_t k = 0; k < points.size(); ++k) EXPECT_EQ(points[k].index, k);
}

// A "scene" axis starts each point from one of its scene files, and the other axes apply to that
// scene: material.ior reaches the one-sphere scene's material and the two-object scene's subject.
TEST(SweepSpec, ASceneAxisSwitchesTheBaseSceneUnderTheOtherAxes) {
    const SweepSpec spec = parse_sweep_spec(json::parse(R"({
      "scene": "default.json",
      "axes": [{"path": "scene", "values": ["default.json", "glass_beside_chrome.json"]},
               {"path": "material.ior", "values": [1.33, 2.0]}]})"),
                                            "sweep.json", GLASSBENCH_SOURCE_DIR "/assets/scenes");
    const auto points = sweep_points(spec);
    ASSERT_EQ(points.size(), 4u);
    EXPECT_EQ(points[0].params["scene"], "default.json");
    EXPECT_EQ(points[0].scene.objects.size(), 1u);
    EXPECT_EQ(points[3].params["scene"], "glass_beside_chrome.json");
    ASSERT_EQ(points[3].scene.objects.size(), 2u);
    EXPECT_EQ(points[3].scene.material().ior, 2.0);
    EXPECT_EQ(points[3].scene.objects[1].material.kind, MaterialKind::mirror);
    EXPECT_EQ(points[3].truth.objects.size(), 2u);
    EXPECT_THROW(parse_sweep_spec(json::parse(R"({"scene": {}, "axes": [{"path": "scene", "values": [1]}]})"), "s.json", "."),
                 InputError);
}

TEST(SweepSpec, TheEnvironmentDistanceIsAnAxisTheTruthSharesToo) {
    const auto points = sweep_points(spec_of(R"({
      "scene": {"camera": {"width": 16, "height": 16}, "sphere": {"center": [0.5, 0, 0]}},
      "axes": [{"path": "environment.distance", "values": ["infinite", 1000000, 6]}]
    })"));
    ASSERT_EQ(points.size(), 3u);
    EXPECT_FALSE(points[0].scene.environment.finite());
    EXPECT_EQ(points[1].scene.environment.distance, 1e6);
    EXPECT_EQ(points[2].scene.environment.distance, 6.0);
    EXPECT_EQ(points[2].truth.environment.distance, 6.0);  // the truth is the same nearby world
}

TEST(SweepSpec, ShardsPartitionThePointsWhateverTheirCount) {
    const auto points = sweep_points(spec_of(kTwoAxes));
    for (int n = 1; n <= 7; ++n) {
        std::multiset<std::size_t> seen;
        for (int i = 0; i < n; ++i)
            for (const auto& p : shard_points(points, i, n)) seen.insert(p.index);
        EXPECT_EQ(seen.size(), points.size());
        EXPECT_EQ(std::set<std::size_t>(seen.begin(), seen.end()).size(), points.size());  // no duplicates
    }
}

TEST(SweepSpec, ShardArgumentIsParsedStrictly) {
    int i = -1, n = -1;
    parse_shard("2/5", i, n);
    EXPECT_EQ(i, 2);
    EXPECT_EQ(n, 5);
    for (const char* bad : {"5/5", "-1/3", "1", "a/b", "1/0", "1/3x", ""}) EXPECT_THROW(parse_shard(bad, i, n), InputError) << bad;
}

namespace {

// A fake environment for shard_from_environment: the variables given, every other one unset.
VariableLookup environment_of(std::map<std::string, std::string> variables) {
    return [variables = std::move(variables)](const char* name) -> const char* {
        const auto it = variables.find(name);
        return it == variables.end() ? nullptr : it->second.c_str();
    };
}

std::string shard_error(const std::map<std::string, std::string>& variables) {
    int i = -1, n = -1;
    try {
        shard_from_environment(environment_of(variables), i, n);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error: shard " + std::to_string(i) + "/" + std::to_string(n);
}

}  // namespace

TEST(SweepSpec, ShardAutoReadsTheGenericPair) {
    int i = -1, n = -1;
    shard_from_environment(environment_of({{"GLASSBENCH_SHARD_INDEX", "3"}, {"GLASSBENCH_SHARD_COUNT", "4"}}), i, n);
    EXPECT_EQ(i, 3);
    EXPECT_EQ(n, 4);
}

// Task ids run over --array's values: 1-4 is shards 0..3 as 0-3 is.
TEST(SweepSpec, ShardAutoOffsetsASlurmTaskIdByTheArraysFirstId) {
    int i = -1, n = -1;
    shard_from_environment(environment_of({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"},
                                           {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_MAX", "4"}}), i, n);
    EXPECT_EQ(i, 2);
    EXPECT_EQ(n, 4);
}

// GNU parallel run inside a Slurm task inherits the task's variables; the generic pair, set on
// purpose, is the one meant.
TEST(SweepSpec, ShardAutoPrefersTheGenericPairToSlurms) {
    int i = -1, n = -1;
    shard_from_environment(environment_of({{"GLASSBENCH_SHARD_INDEX", "1"}, {"GLASSBENCH_SHARD_COUNT", "2"},
                                           {"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_COUNT", "8"},
                                           {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "7"}}), i, n);
    EXPECT_EQ(i, 1);
    EXPECT_EQ(n, 2);
    // Half a generic pair is an error, not a fall-back to Slurm's.
    EXPECT_NE(shard_error({{"GLASSBENCH_SHARD_INDEX", "1"}, {"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_COUNT", "8"},
                           {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "7"}})
                  .find("GLASSBENCH_SHARD_INDEX is set but GLASSBENCH_SHARD_COUNT is not"),
              std::string::npos);
}

TEST(SweepSpec, ShardAutoRefusesBadValuesNamingTheVariable) {
    const std::map<std::string, std::string> slurm{{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "4"},
                                                   {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "3"}};
    const auto with = [&](std::map<std::string, std::string> base, const std::string& key, const char* value) {
        if (value) base[key] = value;
        else base.erase(key);
        return base;
    };
    const std::map<std::string, std::string> generic{{"GLASSBENCH_SHARD_INDEX", "0"}, {"GLASSBENCH_SHARD_COUNT", "4"}};
    const std::vector<std::pair<std::map<std::string, std::string>, std::string>> cases{
        {{}, "neither GLASSBENCH_SHARD_INDEX/GLASSBENCH_SHARD_COUNT nor"},
        {with(generic, "GLASSBENCH_SHARD_INDEX", "x"), "GLASSBENCH_SHARD_INDEX=\"x\" is not a decimal integer"},
        {with(generic, "GLASSBENCH_SHARD_INDEX", ""), "GLASSBENCH_SHARD_INDEX=\"\" is not a decimal integer"},
        {with(generic, "GLASSBENCH_SHARD_INDEX", " 1"), "GLASSBENCH_SHARD_INDEX=\" 1\" is not a decimal integer"},
        {with(generic, "GLASSBENCH_SHARD_COUNT", "4.0"), "GLASSBENCH_SHARD_COUNT=\"4.0\" is not a decimal integer"},
        {with(generic, "GLASSBENCH_SHARD_INDEX", "-1"), "GLASSBENCH_SHARD_INDEX=-1 is outside [0, 2147483647]"},
        {with(generic, "GLASSBENCH_SHARD_COUNT", "99999999999"), "GLASSBENCH_SHARD_COUNT=99999999999 is outside"},
        {with(generic, "GLASSBENCH_SHARD_INDEX", "4"), "GLASSBENCH_SHARD_INDEX=4 must be below GLASSBENCH_SHARD_COUNT=4"},
        {with(generic, "GLASSBENCH_SHARD_COUNT", "0"), "GLASSBENCH_SHARD_COUNT=0 must be at least 1"},
        {with(generic, "GLASSBENCH_SHARD_INDEX", nullptr), "GLASSBENCH_SHARD_COUNT is set but GLASSBENCH_SHARD_INDEX is not"},
        {with(slurm, "SLURM_ARRAY_TASK_COUNT", nullptr), "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not"},
        {with(slurm, "SLURM_ARRAY_TASK_MIN", nullptr), "SLURM_ARRAY_TASK_MIN is not set"},
        {with(slurm, "SLURM_ARRAY_TASK_ID", "two"), "SLURM_ARRAY_TASK_ID=\"two\" is not a decimal integer"},
        {with(slurm, "SLURM_ARRAY_TASK_ID", "4"), "SLURM_ARRAY_TASK_ID=4 is above SLURM_ARRAY_TASK_MAX=3"},
        {with(slurm, "SLURM_ARRAY_TASK_MAX", "6"), "must be a range without gaps or steps such as --array=0-3"},  // --array=0-6:2
    };
    for (const auto& [variables, fragment] : cases) {
        const std::string message = shard_error(variables);
        EXPECT_NE(message.find(fragment), std::string::npos) << "expected \"" << fragment << "\" in: " << message;
        EXPECT_EQ(message.rfind("--shard auto: ", 0), 0u) << message;
    }
}

TEST(SweepSpec, AnInvalidAxisValueNamesTheSpecThePointAndTheField) {
    try {
        spec_of(R"({"scene": {}, "axes": [{"path": "material.ior", "values": [1.5, -2]}]})");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("sweep.json"), std::string::npos) << m;
        EXPECT_NE(m.find("point 1"), std::string::npos) << m;
        EXPECT_NE(m.find("material.ior: must be > 0"), std::string::npos) << m;
    }
    EXPECT_THROW(spec_of(R"({"scene": {}, "axes": []})"), InputError);
    EXPECT_THROW(spec_of(R"({"scene": {}, "axes": [{"path": "a", "values": [1]}], "extra": 1})"), InputError);
}

TEST(SweepSpec, ReferenceCacheKeyIgnoresWhatOnlyTheRasterUses) {
    const auto points = sweep_points(spec_of(kTwoAxes));
    // Same IOR, different raster method: same reference. Different IOR: different reference.
    EXPECT_EQ(reference_cache_key(points[0].scene), reference_cache_key(points[2].scene));
    EXPECT_NE(reference_cache_key(points[0].scene), reference_cache_key(points[1].scene));
    Scene a = points[0].scene, b = points[0].scene;
    b.material().fresnel_approx.scale = 4.0;
    EXPECT_EQ(reference_cache_key(a), reference_cache_key(b));
    b.reference.spp = 64;
    EXPECT_NE(reference_cache_key(a), reference_cache_key(b));
}

// The same env.exr path with other bytes behind it is another truth (and the same bytes, the same).
TEST(SweepSpec, ReferenceCacheKeyFollowsTheEnvironmentFileContents) {
    const std::string dir = (std::filesystem::temp_directory_path() / ("cachekey-" + std::to_string(getpid()))).string();
    std::filesystem::create_directories(dir);
    Image env(8, 4, {"R", "G", "B"});
    write_exr(dir + "/env.exr", env);
    Scene scene;
    scene.base_dir = dir;
    scene.environment.kind = EnvironmentKind::equirect;
    scene.environment.equirect = "env.exr";
    const std::string before = reference_cache_key(scene);
    EXPECT_EQ(reference_cache_key(scene), before);
    env.pixels[0] = 1.0f;
    write_exr(dir + "/env.exr", env);
    EXPECT_NE(reference_cache_key(scene), before);
    std::filesystem::remove_all(dir);
}

TEST(SweepSpec, SetJsonPathCreatesIntermediateObjects) {
    json doc = json::object();
    set_json_path(doc, "material.normal_map.strength", 2.0);
    EXPECT_EQ(doc["material"]["normal_map"]["strength"], 2.0);
    json leaf = {{"material", 3}};
    EXPECT_THROW(set_json_path(leaf, "material.ior", 1.0), InputError);
}

TEST(SweepSpec, TruthSettingsApplyToTheGroundTruthOnly) {
    const auto points = sweep_points(spec_of(R"({"scene": {}, "truth": {"spp": 64},
        "axes": [{"path": "reference.spp", "values": [1, 4]}]})"));
    EXPECT_EQ(points[1].scene.reference.spp, 4);
    EXPECT_EQ(points[1].truth.reference.spp, 64);
    EXPECT_THROW(spec_of(R"({"scene": {}, "truth": {"spp": 3}, "axes": [{"path": "material.ior", "values": [1.5]}]})"), InputError);
}

TEST(SweepSpec, VariantAxesSetSeveralPathsTogether) {
    const auto points = sweep_points(spec_of(R"({"scene": {}, "axes": [
        {"variants": [{"raster.method": "fresnel"}, {"raster.method": "reference", "reference.spp": 4}]},
        {"path": "material.ior", "values": [1.2, 1.5]}]})"));
    ASSERT_EQ(points.size(), 4u);
    EXPECT_EQ(points[0].scene.reference.spp, 16);  // the default where a variant does not set it
    EXPECT_EQ(points[2].scene.raster.method, "reference");
    EXPECT_EQ(points[2].scene.reference.spp, 4);
    EXPECT_EQ(points[3].params["reference.spp"], 4);
    EXPECT_THROW(spec_of(R"({"scene": {}, "axes": [{"variants": [3]}]})"), InputError);
    EXPECT_THROW(spec_of(R"({"scene": {}, "axes": [{"variants": [{"a": 1}], "path": "b", "values": [1]}]})"), InputError);
}

// Every shipped spec loads and expands (a typo in a path or value fails here, not in make bench).
// The convergence spec times the reference alone: its truth is a grid, which no point shares, and
// its points are the two sampling choices over the same spp ladder.
TEST(SweepSpec, ShippedSpecsLoadAndTheConvergenceSpecTimesTheReferenceAlone) {
    for (const char* name : {"convergence", "demo", "speed_accuracy", "tessellation"})
        EXPECT_FALSE(sweep_points(load_sweep_spec(std::string(GLASSBENCH_SOURCE_DIR) + "/assets/sweeps/" + name + ".json")).empty()) << name;
    const auto points = sweep_points(load_sweep_spec(std::string(GLASSBENCH_SOURCE_DIR) + "/assets/sweeps/convergence.json"));
    ASSERT_EQ(points.size(), 20u);
    for (const auto& p : points) {
        EXPECT_EQ(p.scene.raster.method, "reference");
        EXPECT_EQ(p.truth.reference.sampling, PixelSampling::grid);
        EXPECT_EQ(p.truth.reference.spp, 4096);
        EXPECT_LT(p.scene.reference.spp, p.truth.reference.spp);
    }
    EXPECT_EQ(points.front().scene.reference.sampling, PixelSampling::stratified);
    EXPECT_EQ(points.back().scene.reference.sampling, PixelSampling::grid);
}

// The command line's overrides patch every point's scene before the axes: a field no axis sets
// takes the override, a field an axis sets keeps the axis's value, and the hash tells the runs apart.
TEST(SweepSpec, OverridesPatchEveryPointBeforeTheAxes) {
    const auto document = json::parse(kTwoAxes);
    const std::vector<SceneOverride> overrides{parse_set_override("camera.width=24"), parse_set_override("material.ior=2.0")};
    const SweepSpec plain = parse_sweep_spec(document, "sweep.json", ".");
    const SweepSpec patched = parse_sweep_spec(document, "sweep.json", ".", overrides);
    const auto points = sweep_points(patched);
    ASSERT_EQ(points.size(), 6u);
    for (const auto& p : points) {
        EXPECT_EQ(p.scene.camera.width, 24);
        EXPECT_EQ(p.truth.camera.width, 24);
        EXPECT_NE(p.scene.material().ior, 2.0);  // the ior axis has the last word
    }
    EXPECT_NE(plain.hash, patched.hash);
    EXPECT_THROW(parse_sweep_spec(document, "sweep.json", ".", {parse_set_override("camera.width=0")}), InputError);
}

// A sweep's user shader is keyed by its bytes: editing the file (same path) changes the spec's
// hash, so a shard run before the edit does not merge with one run after; restoring the bytes
// restores the hash.
TEST(SweepSpec, TheHashFollowsTheUserShadersContents) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("gb-spec-shader-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto write_shader = [&](const std::string& body) {
        std::ofstream(dir / "mine.glsl") << "vec3 user_shade(Surface s) { return " << body << "; }\n";
    };
    const auto document = json::parse(R"({"scene": {"camera": {"width": 8, "height": 8}, "raster": {"shader": "mine.glsl"}},
                                          "axes": [{"path": "raster.method", "values": ["shader", "fresnel"]}]})");
    write_shader("env(s.normal)");
    const std::uint64_t first = parse_sweep_spec(document, "sweep.json", dir.string()).hash;
    write_shader("env(reflect(s.incident, s.normal))");
    const std::uint64_t edited = parse_sweep_spec(document, "sweep.json", dir.string()).hash;
    write_shader("env(s.normal)");
    const std::uint64_t restored = parse_sweep_spec(document, "sweep.json", dir.string()).hash;
    std::filesystem::remove_all(dir);
    EXPECT_NE(first, edited);
    EXPECT_EQ(first, restored);
}

// A scene axis crossed with a method axis: the points whose method cannot draw their scene
// (sphere-exact on a mesh) are left out and listed with the reason; their indices stay gaps, so
// shards and merges keep their numbering; a spec whose every point is left out is refused.
TEST(SweepSpec, PointsWhoseMethodCannotDrawTheirSceneAreLeftOut) {
    const auto document = json::parse(R"({
      "scene": "default.json",
      "axes": [{"path": "scene", "values": ["default.json", "torus_glass.json"]},
               {"path": "raster.method", "values": ["fresnel", "sphere-exact"]}]})");
    const SweepSpec spec = parse_sweep_spec(document, "sweep.json", GLASSBENCH_SOURCE_DIR "/assets/scenes");
    const auto points = sweep_points(spec);
    ASSERT_EQ(points.size(), 3u);
    EXPECT_EQ(points[0].index, 0u);
    EXPECT_EQ(points[2].index, 2u);
    ASSERT_EQ(spec.skipped.size(), 1u);
    EXPECT_EQ(spec.skipped[0].index, 3u);
    EXPECT_EQ(spec.skipped[0].params["raster.method"], "sphere-exact");
    EXPECT_NE(spec.skipped[0].why.find("objects[0], a mesh"), std::string::npos);
    const auto only_meshes = json::parse(R"({"scene": "torus_glass.json", "axes": [{"path": "raster.method", "values": ["sphere-exact"]}]})");
    EXPECT_THROW(parse_sweep_spec(only_meshes, "sweep.json", GLASSBENCH_SOURCE_DIR "/assets/scenes"), InputError);
}

// A spec's built-in failure axes build their points with the stability sweep's builders
// (failure_scenes.h), so a sweep's neighbour point is the stability run's to the last bit.
TEST(SweepSpec, BuiltinNeighbourAxisCrossesPathAxesAndMatchesTheStabilityScene) {
    const auto spec = spec_of(R"({"scene": {"camera": {"width": 16, "height": 16}},
      "axes": [{"path": "material.ior", "values": [1.33, 1.5]}, {"builtin": "neighbour", "values": ["none", 0.5]}]})");
    const auto points = sweep_points(spec);
    ASSERT_EQ(points.size(), 4u);
    EXPECT_EQ(points[0].params["neighbour.gap_radii"], "none");
    EXPECT_EQ(points[0].scene.objects.size(), 1u);
    ASSERT_EQ(points[3].scene.objects.size(), 2u);
    ASSERT_EQ(points[3].truth.objects.size(), 2u);  // the truth sees the neighbour too
    EXPECT_EQ(points[3].params["neighbour.gap_radii"], 0.5);
    EXPECT_EQ(points[3].scene.material().ior, 1.5);
    EXPECT_EQ(points[3].scene.objects[1].material.kind, MaterialKind::mirror);
    const Scene base = points[2].scene;  // ior 1.5, no neighbour: the base the axis started from
    const Scene expected = failure_scene(base, "neighbour", 0.5);
    EXPECT_EQ(points[3].scene.objects[1].sphere.center, expected.objects[1].sphere.center);
    // Surfaces 0.5 radii apart: centres 2.5 radii apart for two spheres of one radius.
    const double r = base.sphere().radius;
    EXPECT_NEAR(glm::length(points[3].scene.objects[1].sphere.center - points[3].scene.sphere().center), 2.5 * r, 1e-12);
}

TEST(SweepSpec, BuiltinDistanceOffsetAndShapeAxesBuildTheirFailures) {
    const auto distance = sweep_points(spec_of(R"({"scene": {}, "axes": [{"builtin": "distance", "values": ["infinite", 5]}]})"));
    ASSERT_EQ(distance.size(), 2u);
    EXPECT_FALSE(distance[0].scene.environment.finite());
    EXPECT_TRUE(distance[1].truth.environment.finite());
    EXPECT_DOUBLE_EQ(distance[1].scene.environment.distance, 5.0 * distance[1].scene.sphere().radius);
    EXPECT_EQ(distance[1].params["environment.distance"], 5);

    const auto offset = sweep_points(spec_of(R"({"scene": {}, "axes": [{"builtin": "offset", "offset_distance": 10, "values": [0, 2]}]})"));
    ASSERT_EQ(offset.size(), 2u);
    EXPECT_DOUBLE_EQ(offset[1].scene.environment.distance, 10.0 * offset[1].scene.sphere().radius);
    // The glass and the camera move together, the environment stays: the eye-to-glass vector is kept.
    EXPECT_EQ(offset[0].scene.environment.center, offset[1].scene.environment.center);
    const glm::dvec3 moved = offset[1].scene.sphere().center - offset[0].scene.sphere().center;
    EXPECT_NEAR(glm::length(moved), 2.0 * offset[1].scene.sphere().radius, 1e-12);
    EXPECT_NEAR(glm::length(offset[1].scene.camera.eye - offset[0].scene.camera.eye - moved), 0.0, 1e-12);

    const auto shape = parse_sweep_spec(json::parse(R"({"scene": {"raster": {"method": "fresnel"}},
      "axes": [{"builtin": "shape", "values": ["sphere", {"file": "torus.obj", "rotate_deg": [70, 0, 0]}]}]})"),
                                        "sweep.json", GLASSBENCH_SOURCE_DIR "/assets/meshes");
    const auto shapes = sweep_points(shape);
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[1].params["object.shape"], "torus");
    EXPECT_EQ(shapes[1].scene.objects[0].shape, ShapeKind::mesh);
    EXPECT_EQ(shapes[1].truth.objects[0].mesh.transform.rotate_deg, glm::dvec3(70, 0, 0));
    EXPECT_TRUE(std::filesystem::path(shapes[1].scene.objects[0].mesh.file).is_absolute());
}
