#include <cmath>

#include <gtest/gtest.h>

#include "glassbench/compare/ssim.h"

namespace glassbench {
namespace {

constexpr int n = 48;

std::vector<float> plane(float (*f)(int, int)) {
    std::vector<float> v(static_cast<std::size_t>(n) * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) v[static_cast<std::size_t>(y) * n + x] = f(x, y);
    return v;
}

TEST(Ssim, IdenticalImagesGiveOne) {
    const auto a = plane([](int x, int y) { return 0.5f + 0.3f * std::sin(x * 0.7f + y * 0.3f); });
    for (float v : ssim_map(a, a, n, n, {})) EXPECT_NEAR(v, 1.0f, 1e-6);
}

TEST(Ssim, FlatImagesGiveTheLuminanceTerm) {
    // No variance: SSIM = (2 mx my + C1) / (mx^2 + my^2 + C1), C1 = (0.01 L)^2 (Wang et al., Eq. 13).
    const auto a = plane([](int, int) { return 0.5f; }), b = plane([](int, int) { return 0.6f; });
    const double c1 = 1e-4, expected = (2 * 0.5 * 0.6 + c1) / (0.25 + 0.36 + c1);
    // Tolerance: the float window taps sum to 1 only within ~1e-7, which the filtered moments and
    // the quotient amplify to a few 1e-6 (measured 3.6e-6).
    for (float v : ssim_map(a, b, n, n, {})) EXPECT_NEAR(v, expected, 1e-5);
}

TEST(Ssim, DecreasesAsNoiseGrows) {
    const auto a = plane([](int x, int y) { return 0.5f + 0.2f * std::sin(x * 0.5f) * std::cos(y * 0.4f); });
    double last = 1.01;
    for (float amp : {0.01f, 0.05f, 0.1f, 0.2f}) {
        auto b = a;
        for (std::size_t i = 0; i < b.size(); ++i) b[i] += amp * ((i * 2654435761u % 1000) / 500.0f - 1.0f);
        double mean = 0;
        for (float v : ssim_map(a, b, n, n, {})) mean += v;
        mean /= static_cast<double>(b.size());
        EXPECT_LT(mean, last) << "amplitude " << amp;
        last = mean;
    }
}

TEST(Ssim, DynamicRangeScalesTheConstants) {
    // Scaling both images and L by k leaves SSIM unchanged (C1, C2 scale with L^2).
    const auto a = plane([](int x, int) { return 0.1f + 0.01f * x; }), b = plane([](int, int y) { return 0.2f + 0.01f * y; });
    auto a8 = a, b8 = b;
    for (auto& v : a8) v *= 8;
    for (auto& v : b8) v *= 8;
    SsimOptions o8;
    o8.dynamic_range = 8;
    const auto m1 = ssim_map(a, b, n, n, {}), m8 = ssim_map(a8, b8, n, n, o8);
    for (std::size_t i = 0; i < m1.size(); ++i) ASSERT_NEAR(m1[i], m8[i], 1e-4) << i;
}

}  // namespace
}  // namespace glassbench
