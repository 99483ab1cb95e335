// Per-object regions: on a reference whose object_id channel names several objects, compare adds
// "object.<k>" (the object region restricted to object k, less the pixels where two objects meet);
// an image of one object keeps exactly the four regions and the JSON it had; bounds may name an
// object region, and one the image does not have is bad input naming the file and field.
#include <filesystem>

#include <gtest/gtest.h>

#include "glassbench/compare/bounds.h"
#include "glassbench/compare/comparison.h"
#include "glassbench/compare/regions.h"
#include "glassbench/compare/report.h"
#include "run_binary.h"
#include "test_images.h"

namespace glassbench {
namespace {

constexpr int kWidth = 40, kHeight = 20;

// Object 0 covers [4, 16) x [4, 16), object 1 [24, 36) x [4, 16); -1 elsewhere. Hard edges, so
// the silhouette band (radius 2) takes three pixels of each square's border: 6 x 6 interiors.
int square_id(int x, int y) {
    if (y < 4 || y >= 16) return -1;
    if (x >= 4 && x < 16) return 0;
    if (x >= 24 && x < 36) return 1;
    return -1;
}

// A reference as the renderer writes it: colour, coverage, object_id.
Image two_object_reference(const std::function<int(int, int)>& id = square_id) {
    const Image rgb = test::solid_rgb(kWidth, kHeight, 0.5f, 0.5f, 0.5f);
    const Image cov = test::with_channel(rgb, "coverage", [&](int x, int y) { return id(x, y) >= 0 ? 1.0f : 0.0f; });
    return test::with_channel(cov, "object_id", [&](int x, int y) { return static_cast<float>(id(x, y)); });
}

// The reference's colour with object 1's pixels (silhouette included) 0.25 brighter: an error of
// exactly 0.25 on every channel there (0.75 - 0.5 is exact in float), none elsewhere.
Image object_one_brighter() {
    return test::grey_rgb(kWidth, kHeight, [](int x, int y) { return square_id(x, y) == 1 ? 0.75f : 0.5f; });
}

Comparison compare(const Image& ref, const Image& test) {
    return compare_images(ref, test, describe_input("ref.exr", ref), describe_input("test.exr", test), {});
}

std::vector<std::string> json_region_keys(const Comparison& c) {
    const nlohmann::ordered_json regions = comparison_json(c)["regions"];
    std::vector<std::string> keys;
    for (const auto& item : regions.items()) keys.push_back(item.key());
    return keys;
}

TEST(ObjectRegions, OnlyObjectOnesDifferenceShowsInObjectOnesRegion) {
    const Comparison c = compare(two_object_reference(), object_one_brighter());
    ASSERT_NE(c.find_region("object.0"), nullptr);
    ASSERT_NE(c.find_region("object.1"), nullptr);
    EXPECT_EQ(c.find_region("object.0")->pixels, 36u);
    EXPECT_EQ(c.find_region("object.1")->pixels, 36u);
    // Exact: object 0's pixels are identical in both images, object 1's differ by 0.25 in every
    // channel, a difference float holds exactly.
    EXPECT_EQ(c.quantity("object.0", "abs.mean"), 0.0);
    EXPECT_EQ(c.quantity("object.0", "abs.max"), 0.0);
    EXPECT_EQ(c.quantity("object.1", "abs.mean"), 0.25);
    EXPECT_EQ(c.quantity("object.1", "abs.min"), 0.25);
    // The mixed object region is what the per-object regions exist to avoid: half its pixels are
    // object 1's, so its mean is half the difference.
    EXPECT_EQ(c.find_region("object")->pixels, 72u);
    EXPECT_EQ(c.quantity("object", "abs.mean"), 0.125);
}

TEST(ObjectRegions, AppearInReportOrderInJsonTableAndCsv) {
    const Comparison c = compare(two_object_reference(), object_one_brighter());
    const std::vector<std::string> expected{"image", "object", "object.0", "object.1", "background", "silhouette"};
    EXPECT_EQ(c.regions.names(), expected);
    EXPECT_EQ(json_region_keys(c), expected);
    EXPECT_NE(comparison_table(c, "flip").find("\nobject.1 "), std::string::npos);
}

TEST(ObjectRegions, SingleObjectImageKeepsTheFourRegionsAndItsJson) {
    const auto one = [](int x, int y) { return square_id(x, y) == 1 ? 1 : -1; };  // only object 1 in view
    const Image ref = two_object_reference(one);
    const Comparison c = compare(ref, object_one_brighter());
    EXPECT_EQ(json_region_keys(c), (std::vector<std::string>{"image", "object", "background", "silhouette"}));
    // Without the object_id channel the regions' JSON is the same, byte for byte.
    const Image without = ref.select({"R", "G", "B", "coverage"});
    const Comparison plain = compare(without, object_one_brighter());
    EXPECT_EQ(comparison_json(c)["regions"].dump(), comparison_json(plain)["regions"].dump());
}

TEST(ObjectRegions, PixelsNearWhereTwoObjectsMeetBelongToNoObjectRegion) {
    // Two squares side by side, touching at x = 16: coverage is full across, so no silhouette
    // separates them, but a pixel on either side of the seam may hold samples of both, and the
    // rim of the front one is as grazing as at the background. The id edge (x = 15, 16) widened
    // by the silhouette radius (2) plus one is kept out of both: x in [12, 19].
    const auto touching = [](int x, int y) { return y < 4 || y >= 16 || x < 4 || x >= 28 ? -1 : x < 16 ? 0 : 1; };
    const Comparison c = compare(two_object_reference(touching), test::solid_rgb(kWidth, kHeight, 0.5f, 0.5f, 0.5f));
    const auto object = c.regions.mask("object"), zero = c.regions.mask("object.0"), one = c.regions.mask("object.1");
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * kWidth + x;
            const bool seam = x >= 12 && x <= 19;
            EXPECT_EQ(zero[i] + one[i], object[i] && !seam ? 1 : 0) << x << "," << y;
            if (zero[i]) {
                EXPECT_EQ(touching(x, y), 0);
            }
            if (one[i]) {
                EXPECT_EQ(touching(x, y), 1);
            }
        }
}

TEST(ObjectRegions, NameSyntaxHasOneSpellingPerObject) {
    EXPECT_EQ(object_region_name(3), "object.3");
    EXPECT_EQ(object_region_id("object.0"), 0);
    EXPECT_EQ(object_region_id("object.12"), 12);
    for (const char* bad : {"object.", "object.01", "object.-1", "object.1x", "object.1234567", "object", "objects.1"})
        EXPECT_EQ(object_region_id(bad), -1) << bad;
    EXPECT_TRUE(is_region_name("object.7"));
    EXPECT_TRUE(is_region_name("silhouette"));
    EXPECT_FALSE(is_region_name("rim"));
}

TEST(ObjectRegions, ObjectIdThatIsNotAnIndexIsBadInputNamingTheFile) {
    const Image ref = test::with_channel(test::with_channel(test::solid_rgb(8, 8, 0.5f, 0.5f, 0.5f), "coverage",
                                                            [](int, int) { return 1.0f; }),
                                         "object_id", [](int x, int) { return x == 3 ? 0.5f : 0.0f; });
    try {
        compare(ref, test::solid_rgb(8, 8, 0.5f, 0.5f, 0.5f));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ref.exr: channel object_id: pixel (3, 0) holds 0.5"), std::string::npos) << e.what();
    }
}

class ObjectBounds : public ::testing::Test {
protected:
    void SetUp() override { dir = test::make_temp_dir("object_bounds"); }
    void TearDown() override { std::filesystem::remove_all(dir); }
    CheckResult check(const std::string& bounds_text) {
        test::write_file(dir + "/b.json", bounds_text);
        return check_bounds(load_bounds(dir + "/b.json"), compare(two_object_reference(), object_one_brighter()));
    }
    std::string dir;
};

TEST_F(ObjectBounds, BoundOnObjectOnePassesAboveItsErrorAndFailsBelow) {
    // Object 1's abs.mean is 0.25 exactly: a limit a little either side of it decides.
    EXPECT_EQ(check(R"({"bounds": [{"region": "object.1", "quantity": "abs.mean", "fail_above": 0.26}]})").verdict, Verdict::pass);
    const CheckResult fail = check(R"({"bounds": [{"region": "object.1", "quantity": "abs.mean", "fail_above": 0.24}]})");
    EXPECT_EQ(fail.verdict, Verdict::fail);
    EXPECT_EQ(fail.results.at(0).value, 0.25);
    // Object 0 is untouched: even a zero limit passes (fail only when the value exceeds it).
    EXPECT_EQ(check(R"({"bounds": [{"region": "object.0", "quantity": "abs.max", "fail_above": 0}]})").verdict, Verdict::pass);
}

TEST_F(ObjectBounds, BoundOnAnObjectTheImageLacksNamesTheFileAndField) {
    try {
        check(R"({"bounds": [{"region": "object.7", "quantity": "abs.mean", "fail_above": 0.1}]})");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("b.json: bounds[0].region: \"object.7\" is not a region of ref.exr (its regions: "
                                             "image, object, object.0, object.1, background, silhouette)"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace glassbench
