#include <cmath>

#include <gtest/gtest.h>

#include "glassbench/compare/regions.h"

namespace glassbench {
namespace {

// Coverage of a disc of radius r centred in a w x h image, 4x4 supersampled per pixel, so the
// rim has partially covered pixels as a renderer's would.
std::vector<float> disc(int w, int h, double r) {
    std::vector<float> c(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int in = 0;
            for (int sy = 0; sy < 4; ++sy)
                for (int sx = 0; sx < 4; ++sx) {
                    const double px = x + (sx + 0.5) / 4 - w / 2.0, py = y + (sy + 0.5) / 4 - h / 2.0;
                    in += px * px + py * py < r * r;
                }
            c[static_cast<std::size_t>(y) * w + x] = in / 16.0f;
        }
    return c;
}

TEST(Regions, ObjectBackgroundAndSilhouettePartitionTheImage) {
    const int w = 64, h = 48;
    const Regions r = regions_from_coverage(disc(w, h, 15), w, h, {}, "test");
    const auto all = r.mask("image");
    const auto obj = r.mask("object"), bg = r.mask("background"), band = r.mask("silhouette");
    std::size_t counts[3] = {0, 0, 0};
    for (std::size_t i = 0; i < all.size(); ++i) {
        EXPECT_EQ(obj[i] + bg[i] + band[i], 1) << "pixel " << i;
        EXPECT_EQ(all[i], 1);
        counts[0] += obj[i];
        counts[1] += bg[i];
        counts[2] += band[i];
    }
    // Every region is non-empty for a disc well inside the image.
    for (auto n : counts) EXPECT_GT(n, 0u);
}

TEST(Regions, BandCoversEveryPartialPixelAndItsRadius) {
    const int w = 64, h = 64;
    const auto cov = disc(w, h, 20);
    RegionOptions o;
    o.silhouette_radius = 2;
    const Regions r = regions_from_coverage(cov, w, h, o, "test");
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            const float c = cov[i];
            if (c > 1e-3f && c < 1 - 1e-3f) {
                EXPECT_EQ(r.labels[i], Region::silhouette);
            }
            // Far from the rim (more than radius + 2 pixels), pixels are object or background.
            const double d = std::hypot(x + 0.5 - w / 2.0, y + 0.5 - h / 2.0);
            if (d < 20 - 5) {
                EXPECT_EQ(r.labels[i], Region::object);
            } else if (d > 20 + 5) {
                EXPECT_EQ(r.labels[i], Region::background);
            }
        }
}

TEST(Regions, HardMaskEdgeMakesABandToo) {
    // A binary mask (no partial pixels): left half object. The band is columns 31-1..32+1 with radius 1.
    const int w = 64, h = 8;
    std::vector<float> cov(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) cov[static_cast<std::size_t>(y) * w + x] = x < 32 ? 1.0f : 0.0f;
    RegionOptions o;
    o.silhouette_radius = 1;
    const Regions r = regions_from_coverage(cov, w, h, o, "test");
    for (int x = 0; x < w; ++x) {
        const Region expected = x >= 30 && x <= 33 ? Region::silhouette : x < 32 ? Region::object : Region::background;
        EXPECT_EQ(r.labels[static_cast<std::size_t>(3) * w + x], expected) << "x = " << x;
    }
}

TEST(Regions, MaskCoveragePrefersCoverageThenAlpha) {
    Image m(2, 1, {"R", "A"});
    m.pixels = {0.1f, 0.9f, 0.2f, 0.8f};
    EXPECT_EQ(mask_coverage(m), (std::vector<float>{0.9f, 0.8f}));
    Image g(2, 1, {"Y"});
    g.pixels = {0.25f, 1.0f};
    EXPECT_EQ(mask_coverage(g), (std::vector<float>{0.25f, 1.0f}));
}

}  // namespace
}  // namespace glassbench
