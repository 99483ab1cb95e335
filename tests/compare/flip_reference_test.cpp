// FLIP against NVIDIA's reference implementation. The expected means below were measured with
// NVlabs/flip cpp/FLIP.h at commit 1fd382a5a3d932315e40335abdd85785e5bbf13d (FLIP::evaluate, CPU
// path, default Parameters: PPD = calculatePPD(0.7, 3840, 0.7) = 67.02, tone mapper "aces", start
// and stop exposure and their count computed from the reference; built with g++ -O2, x86-64
// baseline) on the pairs regenerated here from integer hashes and exact float operations. They are
// an independent implementation's numbers, not results of ours; docs/compare.md describes the run.
//
// Tolerance 5e-6 on a mean: rounding alone moves these means by up to 1.9e-6 (NVlabs' code in
// float against the same code in double) and 3.7e-6 (NVlabs' code rebuilt with FMA contraction);
// ours differed from NVlabs' float build by at most 5.3e-7 (per pixel by at most 3.6e-5, near
// zero where FLIP = e^0.7 magnifies rounding). Real deviations move the means more: the feature
// width 0.082 -> 0.083 degrees by 1.2e-5 to 6.5e-5 on every pair, qc 0.7 -> 0.71 by 1.7e-3 to 7.7e-3,
// the red-green b1 0.0053 -> 0.0054 by 2.3e-5 to 4.5e-4, one more CSF tap on each side by 1.3e-5
// (disc_blur) and 7e-5 (stripes_shift), the 0.85 tone-mapping target -> 0.86 by 1.1e-4 (HDR).
#include <cmath>
#include <cstdint>
#include <functional>

#include <gtest/gtest.h>

#include "glassbench/compare/flip.h"

namespace glassbench {
namespace {

constexpr double mean_tolerance = 5e-6;

// A uniform value in [0, 1) from pixel coordinates and a channel: a multiplicative hash, exact on
// every platform (integer arithmetic; the 24-bit result converts to float exactly).
float hash_unit(int x, int y, int c) {
    std::uint32_t v = static_cast<std::uint32_t>(x) * 73856093u ^ static_cast<std::uint32_t>(y) * 19349663u ^
                      static_cast<std::uint32_t>(c + 1) * 83492791u;
    v ^= v >> 13;
    v *= 0x5bd1e995u;
    v ^= v >> 15;
    return static_cast<float>(v >> 8) / 16777216.0f;
}

using Pixel = std::function<void(int, int, float*)>;

ColourPlanes make(int w, int h, const Pixel& f) {
    ColourPlanes p;
    p.width = w;
    p.height = h;
    const auto n = static_cast<std::size_t>(w) * h;
    p.r.resize(n);
    p.g.resize(n);
    p.b.resize(n);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float c[3];
            f(x, y, c);
            const auto i = static_cast<std::size_t>(y) * w + x;
            p.r[i] = c[0];
            p.g[i] = c[1];
            p.b[i] = c[2];
        }
    return p;
}

double mean(FloatView v) {
    double s = 0;
    for (float x : v) s += x;
    return s / static_cast<double>(v.size());
}

// A smooth colour gradient (128x96, every value in [0, 1]).
void gradient(int x, int y, float* c) {
    c[0] = x / 127.0f;
    c[1] = y / 95.0f;
    c[2] = 0.25f + 0.5f * (x + y) / 222.0f;
}

// Diagonal 8-pixel checks of orange-red and blue: edges in every direction.
void checks(int x, int y, float* c) {
    const bool on = ((x / 8 + y / 8) % 2) != 0;
    c[0] = on ? 0.9f : 0.1f;
    c[1] = on ? 0.2f : 0.3f;
    c[2] = on ? 0.1f : 0.8f;
}

// A yellow disc of radius 30 on dark blue with a white line every 12 columns.
void disc(int x, int y, float* c) {
    const int dx = x - 48, dy = y - 48;
    const bool in = dx * dx + dy * dy < 30 * 30, line = (x % 12) == 0;
    c[0] = in ? 0.8f : (line ? 0.9f : 0.05f);
    c[1] = in ? 0.7f : (line ? 0.9f : 0.1f);
    c[2] = in ? 0.2f : (line ? 0.9f : 0.3f);
}

// HDR: 4x4-pixel blocks of random brightness on a staircase of 16 one-stop steps (2^-8 to 2^7,
// exact powers of two) and a disc of radius 10 at (hx, 60) with brightness `peak`.
void hdr_scene(int x, int y, int hx, float peak, float* c) {
    const float base = std::ldexp(0.5f + 0.4f * hash_unit(x / 4, y / 4, 7), x / 10 - 8);
    const int dx = x - hx, dy = y - 60;
    const bool in = dx * dx + dy * dy < 10 * 10;
    c[0] = in ? peak : base;
    c[1] = in ? 0.9f * peak : 0.8f * base;
    c[2] = in ? 0.7f * peak : 0.6f * base;
}

TEST(FlipReference, GradientWithNoiseMatchesNvlabsFlip) {
    // The test adds uniform noise of +-0.04 per channel (some values leave [0, 1]: both clamp).
    const auto ref = make(128, 96, gradient);
    const auto test = make(128, 96, [](int x, int y, float* c) {
        gradient(x, y, c);
        for (int k = 0; k < 3; ++k) c[k] += 0.08f * (hash_unit(x, y, k) - 0.5f);
    });
    EXPECT_NEAR(mean(flip_ldr(ref, test, {})), 0.054555388, mean_tolerance);
}

TEST(FlipReference, ShiftedChecksMatchNvlabsFlip) {
    // The test is the pattern moved by (1, 2) pixels: misplaced edges.
    const auto ref = make(128, 128, checks);
    const auto test = make(128, 128, [](int x, int y, float* c) { checks(x + 1, y + 2, c); });
    EXPECT_NEAR(mean(flip_ldr(ref, test, {})), 0.291568716, mean_tolerance);
}

TEST(FlipReference, BlurredDiscMatchesNvlabsFlip) {
    // The test is a 3x3 box blur of the reference pattern (summed in a fixed order).
    const auto ref = make(96, 96, disc);
    const auto test = make(96, 96, [](int x, int y, float* c) {
        float s[3] = {0, 0, 0}, t[3];
        for (int j = -1; j <= 1; ++j)
            for (int i = -1; i <= 1; ++i) {
                disc(x + i, y + j, t);
                for (int k = 0; k < 3; ++k) s[k] += t[k];
            }
        for (int k = 0; k < 3; ++k) c[k] = s[k] / 9.0f;
    });
    EXPECT_NEAR(mean(flip_ldr(ref, test, {})), 0.118515310, mean_tolerance);
}

TEST(FlipReference, HdrHighlightMatchesNvlabsFlipAndItsExposureRange) {
    // A 4096 highlight over a 16-stop staircase; the test's highlight is 20% dimmer and 2 pixels to
    // the right, and every value carries +-5% multiplicative noise. NVlabs' code chose exposures
    // -10.7755909 to 2.3509603 in 14 steps (float log2 there, double here: 1e-5 stops covers it).
    const auto ref = make(160, 120, [](int x, int y, float* c) { hdr_scene(x, y, 110, 4096.0f, c); });
    const auto test = make(160, 120, [](int x, int y, float* c) {
        hdr_scene(x, y, 112, 3276.8f, c);
        for (int k = 0; k < 3; ++k) c[k] *= 1.0f + 0.1f * (hash_unit(x, y, k + 3) - 0.5f);
    });
    const FlipExposures e = flip_exposure_range(ref, {});
    EXPECT_NEAR(e.start, -10.7755909, 1e-5);
    EXPECT_NEAR(e.stop, 2.3509603, 1e-5);
    EXPECT_EQ(e.count, 14);
    EXPECT_NEAR(mean(flip_hdr(ref, test, e, {})), 0.038069277, mean_tolerance);
}

}  // namespace
}  // namespace glassbench
