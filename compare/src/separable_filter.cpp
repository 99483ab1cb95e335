#include "separable_filter.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

namespace glassbench::detail {

Kernel gaussian_kernel(double sigma, int radius) {
    Kernel k{radius, std::vector<float>(2 * radius + 1)};
    double sum = 0;
    std::vector<double> w(k.taps.size());
    for (int i = -radius; i <= radius; ++i) sum += w[i + radius] = std::exp(-i * i / (2 * sigma * sigma));
    for (std::size_t i = 0; i < w.size(); ++i) k.taps[i] = static_cast<float>(w[i] / sum);
    return k;
}

void filter_rows(const float* in, float* out, int width, int height, const Kernel& k) {
    const int r = k.radius;
    tbb::parallel_for(0, height, [&](int y) {
        // Pad the row with replicated edge values so the inner loop has no branches and vectorises.
        thread_local std::vector<float> padded;
        padded.resize(width + 2 * r);
        const float* row = in + static_cast<std::size_t>(y) * width;
        for (int x = -r; x < width + r; ++x) padded[x + r] = row[std::clamp(x, 0, width - 1)];
        float* dst = out + static_cast<std::size_t>(y) * width;
        for (int x = 0; x < width; ++x) dst[x] = k.taps[0] * padded[x];
        for (int t = 1; t <= 2 * r; ++t) {
            const float w = k.taps[t];
            const float* src = padded.data() + t;
            for (int x = 0; x < width; ++x) dst[x] += w * src[x];
        }
    });
}

void filter_columns(const float* in, float* out, int width, int height, const Kernel& k) {
    const int r = k.radius;
    tbb::parallel_for(0, height, [&](int y) {
        float* dst = out + static_cast<std::size_t>(y) * width;
        auto row = [&](int t) { return in + static_cast<std::size_t>(std::clamp(y + t - r, 0, height - 1)) * width; };
        const float* first = row(0);
        for (int x = 0; x < width; ++x) dst[x] = k.taps[0] * first[x];
        for (int t = 1; t <= 2 * r; ++t) {
            const float w = k.taps[t];
            const float* src = row(t);
            for (int x = 0; x < width; ++x) dst[x] += w * src[x];
        }
    });
}

void filter_separable(const float* in, float* out, float* tmp, int width, int height, const Kernel& kx,
                      const Kernel& ky) {
    filter_rows(in, tmp, width, height, kx);
    filter_columns(tmp, out, width, height, ky);
}

}  // namespace glassbench::detail
