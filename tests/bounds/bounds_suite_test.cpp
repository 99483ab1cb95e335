// The error-bound regression suite: every case of cases.json, rendered with the real `glassbench
// reference` and `glassbench raster`, must pass `glassbench check` on its committed bounds file
// (upper limits: no method gets worse; lower limits: no approximation silently becomes another
// method or exact). The suite never writes the bounds: scripts/regenerate-bounds.sh does, on
// purpose. Further tests show that the suite can fail. Details: docs/testing.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "bounds_cases.h"
#include "glassbench/core/json_file.h"
#include "run_binary.h"

namespace fs = std::filesystem;
using namespace glassbench;
using namespace glassbench::test;

namespace {

const std::string& suite() {
    static const std::string dir = bounds_suite_dir();
    return dir;
}

const std::vector<BoundsCase>& cases() {
    static const std::vector<BoundsCase> all = load_bounds_cases(suite());
    return all;
}

const BoundsCase& case_named(const std::string& name) {
    for (const auto& c : cases())
        if (c.name == name) return c;
    throw std::runtime_error("no case " + name);
}

// References are rendered once per scene and binary and shared by every test process of a run.
std::string reference_of(const BoundsCase& c) { return cached_reference(scene_file(suite(), c), GLASSBENCH_BOUNDS_CACHE); }

RunResult check(const BoundsCase& bounds_of, const std::string& ref, const std::string& test) {
    return run_glassbench({"check", "--bounds", bounds_file(suite(), bounds_of), ref, test});
}

class BoundsSuite : public ::testing::TestWithParam<BoundsCase> {};

}  // namespace

TEST_P(BoundsSuite, CaseStaysWithinItsBounds) {
    const BoundsCase& c = GetParam();
    const std::string dir = make_temp_dir("bounds-" + c.name);
    const std::string test = dir + "/test.exr";
    render_raster(scene_file(suite(), c), c.raster, test);
    const RunResult r = check(c, reference_of(c), test);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err
                              << "\nIf this change is intended, run `make bounds` and commit the new bounds.";
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, BoundsSuite, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BoundsCase>& info) { return info.param.name; });

TEST(BoundsFiles, EveryCaseHasABoundsFileAndEveryBoundsFileACase) {
    std::set<std::string> expected, present;
    for (const auto& c : cases()) expected.insert(c.name + ".json");
    for (const auto& entry : fs::directory_iterator(suite() + "/expected")) present.insert(entry.path().filename().string());
    EXPECT_EQ(present, expected);
}

// Each bound limits its quantity from both sides. A lower limit may only be missing where the
// measured value is so close to 0 that no positive lower limit is meaningful (upper limit 2e-6:
// the 1e-6 floor of the margins above a value of at most 1e-6).
TEST(BoundsFiles, EveryBoundHasUpperAndLowerFailLimits) {
    for (const auto& c : cases()) {
        const nlohmann::json doc = read_json_file(bounds_file(suite(), c));
        ASSERT_FALSE(doc.at("bounds").empty()) << c.name;
        for (const auto& b : doc.at("bounds")) {
            SCOPED_TRACE(c.name + " " + b.dump());
            ASSERT_TRUE(b.contains("fail_above") && b.contains("warn_above"));
            if (b["fail_above"].get<double>() > 2e-6) {
                EXPECT_TRUE(b.contains("fail_below") && b.contains("warn_below"));
            }
        }
    }
}

// No two cases on one scene (so one reference) fit the same bounds: for every pair some quantity
// has disjoint fail intervals, so no image passes both, and a method that silently turned into
// another method of the suite fails. It also shows that the margins are narrower than the real
// differences between methods, geometries and TIR handling.
TEST(BoundsFiles, NoTwoCasesOnOneSceneFitTheSameBounds) {
    using Interval = std::pair<double, double>;
    std::map<std::string, std::map<std::string, Interval>> intervals;
    for (const auto& c : cases()) {
        const nlohmann::json doc = read_json_file(bounds_file(suite(), c));
        for (const auto& b : doc.at("bounds"))
            intervals[c.name][b.at("region").get<std::string>() + " " + b.at("quantity").get<std::string>()] =
                {b.value("fail_below", 0.0), b.at("fail_above").get<double>()};
    }
    for (const auto& a : cases())
        for (const auto& b : cases()) {
            if (a.scene != b.scene || a.name >= b.name) continue;
            bool separated = false;
            for (const auto& [q, ia] : intervals[a.name]) {
                const auto ib = intervals[b.name].find(q);
                if (ib != intervals[b.name].end() && (ia.second < ib->second.first || ib->second.second < ia.first)) separated = true;
            }
            EXPECT_TRUE(separated) << a.name << " and " << b.name << " overlap on every bounded quantity";
        }
}

// The reference compared with itself is exact: the lower limits must catch that.
TEST(BoundsSuiteCanFail, TheReferenceAgainstItselfTripsTheLowerLimits) {
    const BoundsCase& c = case_named("glass_fresnel");
    const std::string ref = reference_of(c);
    const RunResult r = check(c, ref, ref);
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("fail_below"), std::string::npos) << r.out;
}

// A scene whose glass is not the scene's glass (IOR 1.45 instead of 1.52), or whose empirical
// Fresnel bias differs (0.05 instead of 0.1), is a different image: the bounds must fail it.
TEST(BoundsSuiteCanFail, PerturbedMaterialsFailTheFresnelBounds) {
    const BoundsCase& c = case_named("glass_fresnel");
    const std::string ref = reference_of(c);
    for (const nlohmann::json& material : {nlohmann::json{{"ior", 1.45}},
                                           nlohmann::json{{"fresnel_approx", {{"bias", 0.05}}}}}) {
        SCOPED_TRACE(material.dump());
        const std::string dir = make_temp_dir("bounds-perturbed");
        const std::string scene = dir + "/perturbed.json", test = dir + "/test.exr";
        write_scene_variant(scene_file(suite(), c), {{"material", material}}, scene);
        render_raster(scene, c.raster, test);
        const RunResult r = check(c, ref, test);
        EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
        EXPECT_NE(r.out.find("FAIL"), std::string::npos) << r.out;
        fs::remove_all(dir);
    }
}
