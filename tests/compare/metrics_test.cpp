#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "glassbench/compare/comparison.h"
#include "glassbench/core/error.h"
#include "test_images.h"

namespace glassbench {
namespace {

using test::solid_rgb;

Comparison compare(const Image& ref, const Image& test, CompareOptions o = {}) {
    return compare_images(ref, test, describe_input("ref", ref), describe_input("test", test), o);
}

TEST(Compare, IdenticalImagesGiveZeroErrorAndInfinitePsnr) {
    const Image img = test::grey_rgb(32, 32, [](int x, int y) { return ((x ^ y) & 7) / 8.0f; });
    const Comparison c = compare(img, img);
    for (const auto& name : map_names()) {
        if (name == "ssim") continue;
        EXPECT_EQ(c.quantity("image", name + ".max"), 0.0) << name;
    }
    EXPECT_DOUBLE_EQ(c.quantity("image", "ssim.min"), 1.0);
    EXPECT_TRUE(std::isinf(c.quantity("image", "psnr")));
    EXPECT_EQ(c.quantity("image", "rmse"), 0.0);
}

TEST(Compare, ConstantOffsetGivesExactMeanRmseAndPsnr) {
    // Offset 0.1 in R only: |d| per pixel is 0.1/3 over RGB, MSE 0.01/3, PSNR 10 log10(300).
    const Comparison c = compare(solid_rgb(16, 8, 0.5f, 0.4f, 0.3f), solid_rgb(16, 8, 0.6f, 0.4f, 0.3f));
    // Tolerances: float differences of values near 0.5 carry ~3e-8 of rounding.
    EXPECT_NEAR(c.quantity("image", "abs.mean"), 0.1 / 3, 1e-7);
    EXPECT_NEAR(c.quantity("image", "abs.R.mean"), 0.1, 1e-7);
    EXPECT_EQ(c.quantity("image", "abs.G.max"), 0.0);
    EXPECT_NEAR(c.quantity("image", "rmse"), std::sqrt(0.01 / 3), 1e-7);
    EXPECT_NEAR(c.quantity("image", "psnr"), 10 * std::log10(300.0), 1e-5);
    EXPECT_NEAR(c.quantity("image", "abs.Y.mean"), 0.2126 * 0.1, 1e-7);
    EXPECT_NEAR(c.quantity("image", "rel.R.mean"), 0.1 / (0.5 + 0.01), 1e-6);
    EXPECT_NEAR(c.quantity("image", "rmse.R"), 0.1, 1e-7);
}

TEST(Compare, SinglePixelDifferenceIsLocatedAndAveragedExactly) {
    Image ref = solid_rgb(10, 10, 0.2f, 0.2f, 0.2f), test = ref;
    test.at(7, 3, 1) = 0.7f;  // G of pixel (7, 3) off by 0.5
    const Comparison c = compare(ref, test);
    const MapStats& g = c.stats[0].maps[map_index("abs.G")];
    EXPECT_NEAR(g.max, 0.5, 1e-7);
    EXPECT_EQ(g.max_x, 7);
    EXPECT_EQ(g.max_y, 3);
    EXPECT_NEAR(g.mean, 0.5 / 100, 1e-8);
    EXPECT_EQ(g.median, 0.0);
    EXPECT_EQ(g.p99, 0.0);  // 1 pixel in 100: the 99th percentile (rank 99) is still 0
    EXPECT_NEAR(c.quantity("image", "sq.mean"), 0.25 / 300, 1e-9);
    EXPECT_NEAR(g.fraction_over[0], 0.01, 1e-12);
}

TEST(Compare, SizeMismatchIsAnError) {
    EXPECT_THROW(compare(solid_rgb(8, 8, 0, 0, 0), solid_rgb(8, 9, 0, 0, 0)), InputError);
}

TEST(Compare, ColourOrAlphaChannelMismatchIsAnError) {
    const Image a = solid_rgb(8, 8, 0, 0, 0);
    const Image b = test::with_channel(a, "A", [](int, int) { return 1.0f; });
    EXPECT_THROW(compare(a, b), InputError);
}

// The renderers write different auxiliary channels (reference: rays, per-order layers; raster:
// failure flags); comparing their outputs directly must work and compare only the colour.
TEST(Compare, RendererAuxiliaryChannelsAreNotCompared) {
    const Image a = test::with_channel(solid_rgb(8, 8, 0.5f, 0.5f, 0.5f), "order1.R", [](int, int) { return 3.0f; });
    const Image b = test::with_channel(solid_rgb(8, 8, 0.5f, 0.5f, 0.5f), "undefined", [](int, int) { return 1.0f; });
    EXPECT_EQ(compare(a, b).quantity("image", "abs.max"), 0.0);
}

TEST(Compare, NonFiniteIsAnErrorByDefaultAndExcludedOnRequest) {
    Image ref = solid_rgb(8, 8, 0.5f, 0.5f, 0.5f), test = solid_rgb(8, 8, 0.6f, 0.5f, 0.5f);
    test.at(2, 2, 0) = std::nanf("");
    test.at(3, 2, 2) = INFINITY;
    EXPECT_THROW(compare(ref, test), InputError);
    CompareOptions o;
    o.nonfinite = NonFinite::exclude;
    const Comparison c = compare(ref, test, o);
    EXPECT_EQ(c.excluded_pixels, 2u);
    EXPECT_EQ(c.stats[0].pixels, 62u);
    // The remaining 62 pixels all differ by exactly 0.1 in R, so nothing non-finite leaked in.
    EXPECT_NEAR(c.quantity("image", "abs.R.max"), 0.1, 1e-7);
    EXPECT_NEAR(c.quantity("image", "abs.R.min"), 0.1, 1e-7);
    EXPECT_TRUE(std::isfinite(c.quantity("image", "flip.mean")));
}

TEST(Compare, GreyImagesAreComparedAsRgb) {
    Image a(4, 4, {"Y"}), b(4, 4, {"Y"});
    for (auto& v : b.pixels) v = 0.25f;
    const Comparison c = compare(a, b);
    EXPECT_NEAR(c.quantity("image", "abs.mean"), 0.25, 1e-7);
    EXPECT_NEAR(c.quantity("image", "abs.Y.mean"), 0.25, 1e-6);  // weights sum to 1
}

TEST(Compare, HdrFlipIsChosenForValuesAboveOneAndCanBeOverridden) {
    const Image a = solid_rgb(8, 8, 2, 2, 2), b = solid_rgb(8, 8, 3, 2, 2);
    EXPECT_TRUE(compare(a, b).hdr);
    CompareOptions o;
    o.flip_mode = FlipMode::ldr;
    EXPECT_FALSE(compare(a, b, o).hdr);
    EXPECT_FALSE(compare(solid_rgb(8, 8, 0.2f, 0.2f, 0.2f), solid_rgb(8, 8, 0.3f, 0.2f, 0.2f)).hdr);
}

TEST(Compare, UnknownQuantitiesAreRejected) {
    const Image a = solid_rgb(4, 4, 0, 0, 0);
    const Comparison c = compare(a, a);
    EXPECT_TRUE(is_quantity_name("flip.weighted_median"));
    EXPECT_TRUE(is_quantity_name("psnr.Y"));
    EXPECT_FALSE(is_quantity_name("abs.weighted_median"));
    EXPECT_FALSE(is_quantity_name("abs.Q.mean"));
    EXPECT_THROW(c.quantity("image", "nonsense.mean"), InputError);
    EXPECT_THROW(c.quantity("object", "abs.mean"), InputError);  // no coverage: no object region
}

// The progress callback sees every phase once, in order, ending at the total: the two reads are
// compare_files', so compare_images alone reports from the third phase.
TEST(Compare, ProgressReportsEachPhaseInOrder) {
    Image a(8, 8, {"R", "G", "B"}), b(8, 8, {"R", "G", "B"});
    for (std::size_t i = 0; i < a.pixels.size(); ++i) a.pixels[i] = 0.25f, b.pixels[i] = 0.5f;
    std::vector<int> seen;
    CompareOptions options;
    options.progress = [&](int done, int total) {
        EXPECT_EQ(total, kComparePhases);
        seen.push_back(done);
    };
    compare_images(a, b, describe_input("a", a), describe_input("b", b), options);
    EXPECT_EQ(seen, (std::vector<int>{3, 4, 5, 6, 7}));
}

}  // namespace
}  // namespace glassbench
