#include <filesystem>

#include <gtest/gtest.h>

#include "glassbench/compare/bounds.h"
#include "run_binary.h"
#include "test_images.h"

namespace glassbench {
namespace {

class BoundsFile : public ::testing::Test {
protected:
    void SetUp() override { dir = test::make_temp_dir("bounds"); }
    void TearDown() override { std::filesystem::remove_all(dir); }
    // Writes text as a bounds file and returns the message load_bounds throws ("" if none).
    std::string load_error(const std::string& text) {
        test::write_file(dir + "/b.json", text);
        try {
            load_bounds(dir + "/b.json");
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }
    std::string dir;
};

TEST_F(BoundsFile, ValidFileIsRead) {
    test::write_file(dir + "/b.json", R"({"description": "d", "bounds": [
        {"region": "object", "quantity": "flip.mean", "warn_above": 0.1, "fail_above": 0.2, "warn_below": 0.001},
        {"region": "image", "quantity": "psnr", "fail_below": 30, "note": "n"}]})");
    const Bounds b = load_bounds(dir + "/b.json");
    ASSERT_EQ(b.bounds.size(), 2u);
    EXPECT_EQ(b.bounds[0].quantity, "flip.mean");
    EXPECT_EQ(*b.bounds[0].warn_below, 0.001);
    EXPECT_FALSE(b.bounds[0].fail_below.has_value());
    EXPECT_EQ(*b.bounds[1].fail_below, 30);
}

TEST_F(BoundsFile, MalformedFilesNameTheJsonPath) {
    const auto has = [](const std::string& msg, const std::string& part) { return msg.find(part) != std::string::npos; };
    EXPECT_TRUE(has(load_error("{"), "malformed JSON"));
    EXPECT_TRUE(has(load_error(R"({"bounds": []})"), "bounds: expected a non-empty array"));
    EXPECT_TRUE(has(load_error(R"({"bound": []})"), "bounds: missing"));
    EXPECT_TRUE(has(load_error(R"({"bounds": [{"region": "image", "quantity": "flip.mean", "warn_above": 1, "typo": 2}]})"),
                    "bounds[0].typo: unknown key"));
    EXPECT_TRUE(has(load_error(R"({"bounds": [{"region": "image", "quantity": "flip.avg", "warn_above": 1}]})"),
                    "bounds[0].quantity: unknown quantity"));
    EXPECT_TRUE(has(load_error(R"({"bounds": [{"region": "sky", "quantity": "psnr", "warn_above": 1}]})"),
                    "bounds[0].region: must be one of"));
    EXPECT_TRUE(has(load_error(R"({"bounds": [{"region": "image", "quantity": "psnr"}]})"), "needs at least one of"));
    EXPECT_TRUE(has(load_error(R"({"bounds": [{"region": "image", "quantity": "abs.max", "warn_above": 0.3, "fail_above": 0.2}]})"),
                    "bounds[0].warn_above: must be <= fail_above"));
    EXPECT_TRUE(has(load_error(R"({"bounds": [{"region": "image", "quantity": "abs.max", "warn_below": 0.3, "fail_above": 0.2}]})"),
                    "bounds[0].warn_below: must be < fail_above"));
    EXPECT_TRUE(has(load_error(R"({"bounds": [{"region": "image", "quantity": "abs.max", "fail_above": "high"}]})"),
                    "bounds[0].fail_above: expected a number"));
    EXPECT_TRUE(has(load_error(R"({"bounds": [{"quantity": "psnr", "fail_below": 1}]})"), "bounds[0].region: missing"));
}

// Grey 0.5 against a test with R = test_r (no coverage channel: only the image region exists).
Comparison compare_grey(float test_r) {
    const Image ref = test::solid_rgb(8, 8, 0.5f, 0.5f, 0.5f), tst = test::solid_rgb(8, 8, test_r, 0.5f, 0.5f);
    return compare_images(ref, tst, describe_input("r", ref), describe_input("t", tst), {});
}

TEST(Bounds, EveryLimitGivesItsVerdict) {
    // A constant offset of 0.1 in R: abs.mean = 0.1/3, far from every limit below.
    const Comparison c = compare_grey(0.6f);
    auto verdict = [&](Bound b) {
        b.region = "image";
        b.quantity = "abs.mean";
        return check_bounds(Bounds{"b.json", {b}}, c).verdict;
    };
    Bound b;
    b.fail_above = 0.02;
    EXPECT_EQ(verdict(b), Verdict::fail);
    b = {};
    b.warn_above = 0.02;
    b.fail_above = 0.05;
    EXPECT_EQ(verdict(b), Verdict::warn);
    b = {};
    b.warn_below = 0.05;  // suspiciously small error
    EXPECT_EQ(verdict(b), Verdict::warn);
    b = {};
    b.fail_below = 0.05;
    b.warn_above = 0.01;  // fail takes precedence over warn
    EXPECT_EQ(verdict(b), Verdict::fail);
    b = {};
    b.warn_below = 0.01;
    b.warn_above = 0.05;
    EXPECT_EQ(verdict(b), Verdict::pass);
    EXPECT_EQ(exit_code(Verdict::pass), ExitCode::ok);
    EXPECT_EQ(exit_code(Verdict::warn), ExitCode::check_warn);
    EXPECT_EQ(exit_code(Verdict::fail), ExitCode::check_fail);
}

TEST(Bounds, RegionWithoutCoverageIsBadInput) {
    const Comparison c = compare_grey(0.5f);
    Bound b;
    b.region = "object";
    b.quantity = "psnr";
    b.fail_below = 30;
    EXPECT_THROW(check_bounds(Bounds{"b.json", {b}}, c), InputError);
}

TEST(Bounds, InfinitePsnrPassesLowerLimitsAndCrossesUpperOnes) {
    const Comparison c = compare_grey(0.5f);
    Bound b;
    b.region = "image";
    b.quantity = "psnr";
    b.fail_below = 30;
    EXPECT_EQ(check_bounds(Bounds{"b.json", {b}}, c).verdict, Verdict::pass);
    b.warn_above = 90;  // "suddenly exact"
    EXPECT_EQ(check_bounds(Bounds{"b.json", {b}}, c).verdict, Verdict::warn);
}

}  // namespace
}  // namespace glassbench
