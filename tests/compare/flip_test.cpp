#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "glassbench/compare/flip.h"
#include "test_images.h"

namespace glassbench {
namespace {

using test::grey_rgb;
using test::planes;

constexpr int n = 64;

float centre(FloatView map) { return map[static_cast<std::size_t>(n / 2) * n + n / 2]; }

double mean(FloatView v) {
    double s = 0;
    for (float x : v) s += x;
    return s / static_cast<double>(v.size());
}

// Independent evaluation of the colour term for uniform images (where the CSF filters, which sum
// to 1, change nothing): Hunt-adjusted CIELAB of linear sRGB, HyAB, ^0.7, redistributed by the
// paper's Eq. 4 with cmax from green and blue. Uses the rounded IEC 61966-2-1 matrix.
std::array<double, 3> hunt_lab(double r, double g, double b) {
    const double x = 0.4124 * r + 0.3576 * g + 0.1805 * b, y = 0.2126 * r + 0.7152 * g + 0.0722 * b,
                 z = 0.0193 * r + 0.1192 * g + 0.9505 * b;
    auto f = [](double t) { return t > std::pow(6.0 / 29, 3) ? std::cbrt(t) : t / (3 * std::pow(6.0 / 29, 2)) + 4.0 / 29; };
    const double fx = f(x / 0.9505), fy = f(y), fz = f(z / 1.089);
    const double l = 116 * fy - 16;
    return {l, 0.01 * l * 500 * (fx - fy), 0.01 * l * 200 * (fy - fz)};
}

double hyab(const std::array<double, 3>& p, const std::array<double, 3>& q) {
    return std::abs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

double expected_uniform_flip(double ref, double test) {
    const double cmax = std::pow(hyab(hunt_lab(0, 1, 0), hunt_lab(0, 0, 1)), 0.7);
    const double e = std::pow(hyab(hunt_lab(ref, ref, ref), hunt_lab(test, test, test)), 0.7);
    return e < 0.4 * cmax ? 0.95 / (0.4 * cmax) * e : 0.95 + (e - 0.4 * cmax) / (0.6 * cmax) * 0.05;
}

TEST(Flip, DefaultViewingConditionIs67PixelsPerDegree) {
    // 0.7 m from a 0.7 m wide monitor of 3840 pixels (FLIP paper, Section 4).
    EXPECT_NEAR(FlipOptions{}.pixels_per_degree, 67.0206, 1e-4);
}

TEST(Flip, IdenticalImagesGiveZero) {
    const Image img = grey_rgb(n, n, [](int x, int y) { return ((x / 4 + y / 4) % 2) * 0.8f + 0.1f; });
    for (float v : flip_ldr(planes(img), planes(img), {})) EXPECT_EQ(v, 0.0f);
}

TEST(Flip, UniformDifferenceEqualsThePapersColourTerm) {
    // Tolerance: the test uses the 4-digit matrix, the implementation the exact rational one.
    for (double t : {0.25, 0.3, 0.5, 0.9}) {
        const auto map = flip_ldr(planes(grey_rgb(n, n, [](int, int) { return 0.2f; })),
                                  planes(grey_rgb(n, n, [t](int, int) { return static_cast<float>(t); })), {});
        EXPECT_NEAR(centre(map), expected_uniform_flip(0.2, t), 2e-4) << "test grey " << t;
    }
}

TEST(Flip, ErrorGrowsMonotonicallyWithContrast) {
    // A 16x16 square of contrast c on grey 0.3: FLIP (mean and at the centre) rises with c.
    double last_mean = 0, last_centre = 0;
    for (float c : {0.01f, 0.03f, 0.1f, 0.2f, 0.4f, 0.6f}) {
        const auto map = flip_ldr(planes(grey_rgb(n, n, [](int, int) { return 0.3f; })),
                                  planes(grey_rgb(n, n, [c](int x, int y) {
                                      return std::abs(x - n / 2) < 8 && std::abs(y - n / 2) < 8 ? 0.3f + c : 0.3f;
                                  })),
                                  {});
        EXPECT_GT(mean(map), last_mean) << "contrast " << c;
        EXPECT_GT(centre(map), last_centre) << "contrast " << c;
        last_mean = mean(map);
        last_centre = centre(map);
    }
}

TEST(Flip, EdgeShapedDifferenceScoresAboveTheSameFlatDifference) {
    // Reference flat 0.3. Flat test: everything 0.4. Edge test: right half 0.4, so the test has an
    // edge the reference lacks; the feature term (Eq. 6) raises FLIP at the edge above the flat
    // difference, while far from the edge (beyond the filter radii, 10 pixels) both agree.
    const auto ref = planes(grey_rgb(n, n, [](int, int) { return 0.3f; }));
    const auto flat = flip_ldr(ref, planes(grey_rgb(n, n, [](int, int) { return 0.4f; })), {});
    const auto edge = flip_ldr(ref, planes(grey_rgb(n, n, [](int x, int) { return x >= n / 2 ? 0.4f : 0.3f; })), {});
    const float flat_value = centre(flat);
    float edge_max = 0;
    for (int x = n / 2 - 3; x <= n / 2 + 3; ++x) edge_max = std::max(edge_max, edge[static_cast<std::size_t>(n / 2) * n + x]);
    EXPECT_GT(edge_max, flat_value * 1.2f);
    EXPECT_NEAR(edge[static_cast<std::size_t>(n / 2) * n + n - 2], flat_value, 1e-5);
}

TEST(Flip, ToneMapperIsAcesOfPointSixX) {
    EXPECT_EQ(flip_tone_map(0), 0.0f);
    EXPECT_EQ(flip_tone_map(-1), 0.0f);
    EXPECT_EQ(flip_tone_map(1e30f), 1.0f);
    const float x = 0.6f * 1.0f;
    EXPECT_NEAR(flip_tone_map(1.0f), x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 1e-6);
}

// The error terms' power against double pow over every range FLIP meets: HyAB distances up to a
// few hundred (Eq. 4's ^0.7), redistributed errors in [0, 1] raised to 1 - dE_f in [0, 1] (Eq. 6),
// down to subnormal inputs. 1e-6 relative is 8 float ulps: far below what moves a FLIP mean (the
// NVlabs cross-check asserts 5e-6) and far above the bound the series give (about 3 ulps).
TEST(Flip, PowerMatchesPowWithinOneInAMillion) {
    double worst = 0;
    for (float x = 1e-37f; x < 1e3f; x *= 1.0137f)
        for (float y : {0.0f, 0.05f, 0.3f, 0.5f, 0.7f, 0.9f, 1.0f}) {
            const double exact = std::pow(static_cast<double>(x), static_cast<double>(y));
            if (exact < 0x1p-126) continue;  // results below the normal range flush to 0 (documented)
            worst = std::max(worst, std::abs(flip_pow(x, y) - exact) / exact);
        }
    EXPECT_LT(worst, 1e-6);
    EXPECT_EQ(flip_pow(0.0f, 0.7f), 0.0f);
    EXPECT_EQ(flip_pow(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(flip_pow(1.0f, 0.3f), 1.0f);
}

TEST(Flip, ExposureRangeMapsMaxAndMedianLuminanceTo085) {
    // Luminance ramps from 0.01 to 8: start maps the max to 0.85 after tone mapping, stop the median.
    const auto ref = planes(grey_rgb(n, n, [](int x, int y) { return 0.01f + 8.0f * (y * n + x) / (n * n - 1.0f); }));
    const FlipExposures e = flip_exposure_range(ref, {});
    EXPECT_NEAR(flip_tone_map(std::exp2(static_cast<float>(e.start)) * 8.01f), 0.85f, 1e-4);
    const float median = 0.01f + 8.0f * (n * n / 2) / (n * n - 1.0f);
    EXPECT_NEAR(flip_tone_map(std::exp2(static_cast<float>(e.stop)) * median), 0.85f, 1e-3);
    EXPECT_EQ(e.count, std::max(2, static_cast<int>(std::ceil(e.stop - e.start))));
}

TEST(Flip, HdrFlipIsInvariantToScalingBothImages) {
    // The exposure range follows the reference, so scaling both images by 4 (exact in binary
    // floating point) shifts every exposure by -2 stops and leaves the map unchanged.
    auto ref = [](float k) { return grey_rgb(n, n, [k](int x, int y) { return k * (0.1f + 0.05f * ((x + y) % 40)); }); };
    auto tst = [](float k) { return grey_rgb(n, n, [k](int x, int y) { return k * (0.1f + 0.05f * ((x + 2 * y) % 40)); }); };
    const auto a = planes(ref(1)), b = planes(tst(1)), a4 = planes(ref(4)), b4 = planes(tst(4));
    const auto m1 = flip_hdr(a, b, flip_exposure_range(a, {}), {});
    const auto m4 = flip_hdr(a4, b4, flip_exposure_range(a4, {}), {});
    for (std::size_t i = 0; i < m1.size(); ++i) ASSERT_NEAR(m1[i], m4[i], 1e-6) << i;
    EXPECT_GT(mean(m1), 0.01);
}

TEST(Flip, HdrFlipIsZeroForIdenticalImages) {
    const auto a = planes(grey_rgb(n, n, [](int x, int) { return 0.01f * x * x; }));
    for (float v : flip_hdr(a, a, flip_exposure_range(a, {}), {})) EXPECT_EQ(v, 0.0f);
}

}  // namespace
}  // namespace glassbench
