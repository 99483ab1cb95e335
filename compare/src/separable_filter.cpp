#include "separable_filter.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "simd_clones.h"

namespace glassbench::detail {

namespace {

// dst[x] = sum_t taps[t] * src[t][x] for x < width: one output row from 2r+1 input rows (rows of
// the padded row shifted by t for filter_rows, image rows for filter_columns). Taps accumulate in
// order, so every build and clone sums the same way.
GLASSBENCH_SIMD_CLONES
void weighted_row_sum(const float* const* src, const float* taps, int count, float* dst, int width) {
    for (int x = 0; x < width; ++x) dst[x] = taps[0] * src[0][x];
    for (int t = 1; t < count; ++t) {
        const float w = taps[t];
        const float* s = src[t];
        for (int x = 0; x < width; ++x) dst[x] += w * s[x];
    }
}

}  // namespace

Kernel gaussian_kernel(double sigma, int radius) {
    Kernel k{radius, std::vector<float>(2 * radius + 1)};
    double sum = 0;
    std::vector<double> w(k.taps.size());
    for (int i = -radius; i <= radius; ++i) sum += w[i + radius] = std::exp(-i * i / (2 * sigma * sigma));
    for (std::size_t i = 0; i < w.size(); ++i) k.taps[i] = static_cast<float>(w[i] / sum);
    return k;
}

void filter_rows(const float* in, float* out, int width, int height, const Kernel& k) {
    const int r = k.radius, count = 2 * r + 1;
    tbb::parallel_for(0, height, [&](int y) {
        // Pad the row with replicated edge values so the inner loop has no branches and vectorises.
        thread_local std::vector<float> padded;
        thread_local std::vector<const float*> src;
        padded.resize(width + 2 * r);
        src.resize(count);
        const float* row = in + static_cast<std::size_t>(y) * width;
        for (int x = -r; x < width + r; ++x) padded[x + r] = row[std::clamp(x, 0, width - 1)];
        for (int t = 0; t < count; ++t) src[t] = padded.data() + t;
        weighted_row_sum(src.data(), k.taps.data(), count, out + static_cast<std::size_t>(y) * width, width);
    });
}

void filter_columns(const float* in, float* out, int width, int height, const Kernel& k) {
    const int r = k.radius, count = 2 * r + 1;
    tbb::parallel_for(0, height, [&](int y) {
        thread_local std::vector<const float*> src;
        src.resize(count);
        for (int t = 0; t < count; ++t) src[t] = in + static_cast<std::size_t>(std::clamp(y + t - r, 0, height - 1)) * width;
        weighted_row_sum(src.data(), k.taps.data(), count, out + static_cast<std::size_t>(y) * width, width);
    });
}

void filter_separable(const float* in, float* out, float* tmp, int width, int height, const Kernel& kx,
                      const Kernel& ky) {
    filter_rows(in, tmp, width, height, kx);
    filter_columns(tmp, out, width, height, ky);
}

}  // namespace glassbench::detail
