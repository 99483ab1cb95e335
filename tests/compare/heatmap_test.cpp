#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "glassbench/core/error.h"
#include "glassbench/compare/heatmap.h"
#include "run_binary.h"
#include "test_images.h"

namespace glassbench {
namespace {

constexpr int w = 64, h = 64;

Image uniform_heatmap(float value, const HeatmapOptions& o = {}) {
    const std::vector<float> v(static_cast<std::size_t>(w) * h, value);
    return render_heatmap(v, w, h, {}, {0, 1}, o);
}

float luma(const Image& img, int x, int y) { return img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2); }

TEST(Heatmap, MidpointOfMagmaIsEncodedAsItsSrgbColourInPng) {
    // matplotlib's magma(0.5) is #b73779 = (0.716, 0.215, 0.475) in sRGB. OIIO's map is linear, so a
    // correctly encoded PNG reads back (raw, no decoding) as those sRGB values. Tolerance 0.01:
    // 8-bit quantisation plus OIIO's knot interpolation.
    const std::string dir = test::make_temp_dir("heatmap");
    write_png(dir + "/h.png", uniform_heatmap(0.5f));
    ReadOptions raw;
    raw.decode = Decode::raw;
    const Image png = read_image(dir + "/h.png", raw);
    EXPECT_NEAR(png.at(10, 40, 0), 0.716, 0.01);
    EXPECT_NEAR(png.at(10, 40, 1), 0.215, 0.01);
    EXPECT_NEAR(png.at(10, 40, 2), 0.475, 0.01);
    std::filesystem::remove_all(dir);
}

TEST(Heatmap, ColourBarRunsFromTheTopColourToTheBottomColourWithLabels) {
    const Image img = uniform_heatmap(1.0f);
    EXPECT_GT(img.width, w + 16);  // the bar and labels sit right of the map
    const int bar_x = w + 8 + 8, title_h = 12 + 8, pad = 12 / 2 + 3;
    const int top = title_h + pad, bottom = img.height - pad - 1;
    // The map pixel of value 1 has the bar's top colour (within interpolation over one bar row).
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(img.at(5, 30, c), img.at(bar_x, top, c), 0.02) << c;
    EXPECT_GT(luma(img, bar_x, top), 10 * luma(img, bar_x, bottom));
    // Labels: white text pixels right of the bar, where the canvas is otherwise dark grey.
    float brightest = 0;
    for (int y = top; y < bottom; ++y)
        for (int x = w + 8 + 16 + 5; x < img.width; ++x) brightest = std::max(brightest, luma(img, x, y));
    EXPECT_GT(brightest, 1.5f);
}

TEST(Heatmap, LogScalePlacesDecadesEvenly) {
    EXPECT_NEAR(heat_position(1e-2, {1e-3, 1e-1}, HeatScale::log), 0.5, 1e-6);
    EXPECT_NEAR(heat_position(0.25, {0, 1}, HeatScale::linear), 0.25, 1e-6);
    EXPECT_EQ(heat_position(5, {0, 1}, HeatScale::linear), 1.0f);
    EXPECT_EQ(heat_position(0, {1e-3, 1}, HeatScale::log), 0.0f);
}

TEST(Heatmap, AutomaticAndFixedRanges) {
    const std::vector<float> v{0.1f, 0.4f, 0.2f};
    HeatmapOptions o;
    EXPECT_DOUBLE_EQ(heatmap_range(v, {}, "abs", o).hi, 0.4f);
    EXPECT_DOUBLE_EQ(heatmap_range(v, {1, 0, 1}, "abs", o).hi, 0.2f);  // excluded pixel ignored
    EXPECT_DOUBLE_EQ(heatmap_range(v, {}, "flip", o).hi, 1.0);
    EXPECT_DOUBLE_EQ(heatmap_range(v, {}, "ssim", o).lo, 0.1f);
    o.scale = HeatScale::log;
    EXPECT_DOUBLE_EQ(heatmap_range(v, {}, "abs", o).lo, static_cast<double>(0.4f) / 1000);
    o.automatic_range = false;
    o.lo = 0;
    EXPECT_THROW(heatmap_range(v, {}, "abs", o), InputError);  // log needs lo > 0
    o.scale = HeatScale::linear;
    o.lo = 2;
    EXPECT_THROW(heatmap_range(v, {}, "abs", o), InputError);  // lo >= hi
    HeatmapOptions bad;
    bad.colormap = "jet";
    EXPECT_THROW(uniform_heatmap(0.5f, bad), InputError);
}

TEST(Heatmap, SheetSharesOneExposureAcrossReferenceAndTest) {
    const Image ref = test::solid_rgb(w, h, 0.2f, 0.4f, 3.0f), tst = test::solid_rgb(w, h, 0.1f, 0.1f, 0.1f);
    const Image heat = uniform_heatmap(0.5f);
    const Image sheet = render_sheet(test::planes(ref), test::planes(tst), heat, 1.0, {});
    EXPECT_EQ(sheet.width, 2 * (w + 8) + heat.width);
    const int y = 40;  // below the label row
    EXPECT_NEAR(sheet.at(5, y, 0), 0.4f, 1e-6);       // 0.2 * 2^1
    EXPECT_NEAR(sheet.at(5, y, 2), 1.0f, 1e-6);       // 3 * 2 clamped
    EXPECT_NEAR(sheet.at(w + 8 + 5, y, 0), 0.2f, 1e-6);  // test, same gain
}

TEST(Heatmap, AutomaticExposureIsZeroForLdrAndBringsP99ToOneForHdr) {
    EXPECT_EQ(automatic_exposure(test::planes(test::solid_rgb(8, 8, 0.5f, 0.5f, 0.5f))), 0.0);
    EXPECT_NEAR(automatic_exposure(test::planes(test::solid_rgb(8, 8, 4, 4, 4))), -2.0, 1e-5);
}

}  // namespace
}  // namespace glassbench
