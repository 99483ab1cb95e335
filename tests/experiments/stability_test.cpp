// The stability sweep: TIR is counted for a bubble (ior < ior_outside) and not for glass, the
// seed's unguarded refract is reported broken there, failure maps and the summary are written, and
// the failure axes (distance, offset, neighbour, shape) measure growth over their baselines.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include <fmt/format.h>

#include "experiment_scenes.h"
#include "glassbench/core/error.h"
#include "glassbench/core/json_file.h"
#include "glassbench/experiments/stability.h"
#include "glassbench/scene/scene_file.h"
#include "glassbench/scene/validate.h"
#include "run_binary.h"

using namespace glassbench;
namespace fs = std::filesystem;

namespace {

// Options with every axis off, one method, writing to dir: a test turns on the axes it measures.
StabilityOptions no_axes(const std::string& dir, const std::string& method) {
    StabilityOptions options;
    options.out_dir = dir;
    options.methods = {method};
    options.iors = {};
    options.grazing = false;
    options.segments = {};
    options.distances = {};
    options.offsets = {};
    options.gaps = {};
    options.shapes = false;
    return options;
}

}  // namespace

TEST(StabilityPoints, OneAxisAtATimePerMethod) {
    StabilityOptions options;
    options.offsets = {};  // the failure axes of the seed's 1.2 are tested on their own below
    options.gaps = {};
    options.shapes = false;
    options.methods = {"refract", "fresnel"};
    options.iors = {0.8, 1.5};
    options.segments = {8};
    options.distances = {10, 3};
    const auto points = stability_points(test::tiny_glass_scene(), options);
    // Per method: 2 IORs, 2 rim views, 1 tessellation, the infinitely distant baseline and 2 distances.
    ASSERT_EQ(points.size(), 2u * (2 + 2 + 1 + 1 + 2));
    EXPECT_EQ(points[2].params["axis"], "view");
    EXPECT_NE(points[2].scene.camera.target, points[0].scene.camera.target);
    EXPECT_EQ(points[4].scene.sphere().segments, 8);
    EXPECT_EQ(points[4].scene.sphere().rings, 4);
    EXPECT_EQ(points[5].params["environment.distance"], "infinite");
    EXPECT_FALSE(points[5].scene.environment.finite());
    EXPECT_EQ(points[6].params["axis"], "distance");
    EXPECT_EQ(points[6].scene.environment.distance, 10.0);
    EXPECT_EQ(points[6].truth.environment.distance, 10.0);  // the truth sees the same nearby world
    options.methods = {"nonsense"};
    EXPECT_THROW(stability_points(test::tiny_glass_scene(), options), InputError);
}

TEST(StabilityPoints, NearbyEnvironmentHoldsTheEyeAndTheSphere) {
    const Scene scene = test::tiny_glass_scene();  // eye 4 from the centre of a unit sphere
    for (double radii : {100.0, 5.0, 3.0, 2.6}) {
        const Scene s = nearby_environment_placement(scene, radii);
        EXPECT_EQ(s.environment.distance, radii);
        EXPECT_NO_THROW(validate_scene(s)) << radii;
        // Centred on the glass while the eye fits; else between them, both (4 + 1) / 2 from the centre.
        EXPECT_EQ(s.environment.center, radii > 4.0 ? glm::dvec3(0.0) : glm::dvec3(0.0, 0.0, 1.5)) << radii;
    }
    EXPECT_THROW(nearby_environment_placement(scene, 2.5), InputError);  // (4 + 1) / 2 is not inside 2.5
}

TEST(RunStability, TheDistanceAxisMeasuresParallaxFromTheInfiniteBaseline) {
    const std::string dir = test::make_temp_dir("stability_distance");
    StabilityOptions options;
    options.offsets = {};  // the failure axes of the seed's 1.2 are tested on their own below
    options.gaps = {};
    options.shapes = false;
    options.out_dir = dir;
    options.methods = {"fresnel-exact", "parallax"};
    options.iors = {};
    options.grazing = false;
    options.segments = {};
    options.distances = {3};
    options.size = 32;
    options.truth_spp = 1;
    const auto doc = run_stability(test::tiny_glass_scene(), options);
    ASSERT_EQ(doc["points"].size(), 4u);
    const auto error = [&](int k) { return doc["points"][k]["error"].get<double>(); };
    EXPECT_EQ(doc["points"][0]["value"], "infinite");
    EXPECT_EQ(doc["points"][1]["value"], 3.0);
    // A room of 3 radii moves what the sun-lit sky shows in the glass: the direction-only lookup's
    // error grows; the parallax lookup follows the room, so its error grows less.
    EXPECT_GT(error(1), error(0));
    EXPECT_LT(error(3) - error(2), error(1) - error(0));
    EXPECT_TRUE(doc["summary"]["parallax"].contains("distance"));
    EXPECT_NE(stability_table(doc).find("distance"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir + "/charts/07_error_vs_distance.svg"));
    EXPECT_FALSE(fs::exists(dir + "/charts/08_error_vs_gap.svg"));  // no neighbour axis in this run
    fs::remove_all(dir);
}

// Each failure axis of the seed's 1.2 against its baseline: a chrome neighbour shows in the glass
// (inter-object), moving the glass inside a nearby room changes what it sees (moved object), the
// non-convex shapes are measured; a point fails with its cause exactly when its growth over the
// baseline exceeds the threshold, and with self-reflection exactly when its error where the truth's
// light met the shape again exceeds its error where it met nothing.
TEST(RunStability, FailureAxesMeasureGrowthOverTheirBaselines) {
    const std::string dir = test::make_temp_dir("stability_failures");
    StabilityOptions options = no_axes(dir, "fresnel-exact");
    options.offsets = {3};
    options.gaps = {0.25};
    options.shapes = true;
    options.size = 64;  // the trefoil's tube is ~5 px wide: at 32 px every pixel of it is silhouette
    options.truth_spp = 1;
    options.error_threshold = 0.02;
    const auto doc = run_stability(test::tiny_glass_scene(), options);
    std::map<std::string, std::map<std::string, const nlohmann::ordered_json*>> by;
    for (const auto& p : doc["points"]) {
        const std::string value = p["value"].is_string() ? p["value"].get<std::string>() : fmt::format("{}", p["value"].get<double>());
        by[p["axis"]][value] = &p;
    }
    ASSERT_EQ(doc["points"].size(), 7u);  // offset 0 and 3, neighbour none and 0.25, sphere, torus, trefoil
    const auto error = [&](const char* axis, const char* value) { return (*by.at(axis).at(value))["error"].get<double>(); };
    const auto fails_with = [&](const char* axis, const char* value, const char* cause) {
        for (const auto& r : (*by.at(axis).at(value))["fails"])
            if (r == cause) return true;
        return false;
    };
    // The neighbour axis reads the subject's region: object.0 beside the chrome sphere, and the
    // object region of the baseline, whose only object is the subject.
    EXPECT_EQ((*by.at("neighbour").at("0.25"))["error_region"], "object.0");
    EXPECT_EQ((*by.at("neighbour").at("none"))["error_region"], "object");
    EXPECT_EQ((*by.at("offset").at("3"))["error_region"], "object");  // the moved glass is alone
    // The chrome sphere shows in the glass, which the cube map cannot: the subject's error changes.
    EXPECT_NE(error("neighbour", "0.25"), error("neighbour", "none"));
    // The shapes' errors are their own (a torus's mean error over its pixels can be below the
    // sphere's): only the attribution rule is asserted for them.
    EXPECT_GT(error("shape", "torus"), 0.0);
    EXPECT_GT(error("shape", "trefoil"), 0.0);
    EXPECT_NE(error("offset", "3"), error("offset", "0"));
    const double threshold = options.error_threshold;
    EXPECT_EQ(fails_with("neighbour", "0.25", "inter-object"), error("neighbour", "0.25") - error("neighbour", "none") > threshold);
    EXPECT_EQ(fails_with("shape", "torus", "harder shape"), error("shape", "torus") - error("shape", "sphere") > threshold);
    EXPECT_EQ(fails_with("shape", "trefoil", "harder shape"), error("shape", "trefoil") - error("shape", "sphere") > threshold);
    // Self-interaction is told apart per pixel from the truth's met layers: the convex sphere has no
    // pixel whose light mostly met it again, the knotted trefoil tube has (the torus seen through
    // its hole has few or none: what leaves its front tube mostly misses the ring); the neighbour's
    // pixels are where the chrome sphere's light reaches the glass.
    const auto split = [&](const char* axis, const char* value, const char* cls) {
        return (*by.at(axis).at(value))["interaction"][cls];
    };
    EXPECT_EQ(split("shape", "sphere", "self")["pixels"], 0);
    EXPECT_GT(split("shape", "trefoil", "self")["pixels"].get<int>(), 0);
    EXPECT_GT(split("neighbour", "0.25", "inter")["pixels"].get<int>(), 0);
    EXPECT_EQ(split("neighbour", "none", "inter")["pixels"], 0);
    for (const char* shape : {"torus", "trefoil"}) {
        const auto self = split("shape", shape, "self"), direct = split("shape", shape, "direct");
        const bool measured = self["pixels"].get<int>() >= 8 && direct["pixels"].get<int>() >= 8;
        EXPECT_EQ(fails_with("shape", shape, "self-reflection"),
                  measured && self["error"].get<double>() - direct["error"].get<double>() > threshold) << shape;
    }
    EXPECT_EQ(fails_with("offset", "3", "moved object"), error("offset", "3") - error("offset", "0") > threshold);
    EXPECT_FALSE(fails_with("neighbour", "none", "inter-object"));  // a baseline never fails with its own cause
    EXPECT_TRUE(fs::exists(dir + "/meshes/torus.obj"));
    EXPECT_TRUE(fs::exists(dir + "/charts/08_error_vs_gap.svg"));  // one gap and the baseline: a chart
    fs::remove_all(dir);
}

TEST(RunStability, CountsTirForABubbleAndNotForGlass) {
    const std::string dir = test::make_temp_dir("stability");
    StabilityOptions options;
    options.offsets = {};  // the failure axes of the seed's 1.2 are tested on their own below
    options.gaps = {};
    options.shapes = false;
    options.out_dir = dir;
    options.methods = {"refract"};
    options.iors = {0.8, 1.5};
    options.grazing = false;
    options.segments = {};
    options.distances = {};
    options.size = 32;
    options.truth_spp = 1;
    options.error_threshold = 10.0;  // far above any error under the sky: only the pixel flags decide
    const auto doc = run_stability(test::tiny_glass_scene(), options);
    ASSERT_EQ(doc["points"].size(), 2u);
    // Air into a 0.8 bubble: the refracted ray meets TIR where sin(theta) > 0.8 / 1.0003, a rim
    // of the disc's outer 40 % in radius, many pixels even at 32².
    EXPECT_GT(doc["points"][0]["counts"]["tir"].get<int>(), 20);
    EXPECT_EQ(doc["points"][1]["counts"]["tir"].get<int>(), 0);  // entering denser glass never meets TIR
    // The seed's refract does not guard TIR: a cube lookup with the zero vector, undefined.
    const auto& ranges = doc["summary"]["refract"]["ior"];
    ASSERT_EQ(ranges.size(), 1u);
    EXPECT_EQ(ranges[0]["from"].get<double>(), 0.8);
    EXPECT_EQ(ranges[0]["to"].get<double>(), 0.8);
    EXPECT_TRUE(fs::exists(fs::path(dir) / "failures" / "00000.png"));
    EXPECT_NE(stability_table(doc).find("0.8 (undefined directions"), std::string::npos) << stability_table(doc);
    fs::remove_all(dir);
}


// A real scene of two objects (assets/scenes/glass_beside_chrome.json: the glass subject and a
// chrome sphere) at 48²: every neighbour point, its baseline included, shows several objects, and
// the error stability reports is the subject's region's (object.0) in that point's row, not the
// object region's, which holds the chrome spheres' pixels too.
TEST(RunStability, NeighbourAxisReportsTheSubjectsRegionOnASceneOfTwoObjects) {
    const std::string dir = test::make_temp_dir("stability_two_objects");
    StabilityOptions options = no_axes(dir, "fresnel");
    options.gaps = {1.0};  // the added chrome sphere clears the scene's own (a smaller gap overlaps it)
    options.size = 48;
    options.truth_spp = 1;
    const auto doc = run_stability(load_scene(GLASSBENCH_SOURCE_DIR "/assets/scenes/glass_beside_chrome.json"), options);
    const nlohmann::json rows = read_json_file(dir + "/results.json")["rows"];
    ASSERT_EQ(doc["points"].size(), 2u);  // neighbour none and 1
    for (const auto& p : doc["points"]) {
        const auto& stats = rows.at(p["index"].get<std::size_t>())["stats"];
        EXPECT_EQ(p["error_region"], "object.0");
        ASSERT_TRUE(stats.contains("object.0"));
        // The subject's pixels are a part of the object region's, which also holds the chrome's.
        EXPECT_GT(stats["object.0"]["pixels"].get<double>(), 0.0);
        EXPECT_LT(stats["object.0"]["pixels"].get<double>(), stats["object"]["pixels"].get<double>());
        // Exact: the point's error is the number the row's stats hold for the subject's region.
        EXPECT_EQ(p["error"].get<double>(), stats["object.0"]["abs"]["mean"].get<double>());
        EXPECT_NE(p["error"].get<double>(), stats["object"]["abs"]["mean"].get<double>());
    }
    EXPECT_TRUE(fs::exists(dir + "/charts/08_error_vs_gap.svg"));
    fs::remove_all(dir);
}
