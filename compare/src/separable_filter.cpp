#include "separable_filter.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "glassbench/core/simd_clones.h"

namespace glassbench::detail {

namespace {

// Eight floats as one GCC vector (two SSE registers in the baseline clone, one AVX register in
// the x86-64-v3 clone); lane-wise IEEE arithmetic, so results equal the scalar loop's. Unaligned8
// reads eight floats at any float-aligned address (GCC's idiom for unaligned vector loads).
using Float8 = float __attribute__((vector_size(32)));
using Unaligned8 = float __attribute__((vector_size(32), aligned(4), may_alias));

// One block of 8 A outputs for K kernels of equal size over the same rows: each loaded row feeds
// every kernel. Taps accumulate in order, so every build, clone and K sums the same way. The
// outputs accumulate in registers over all taps and are stored once (a store and reload of dst
// per tap had dominated); K * A independent accumulators hide the adds' latency, and
// K * A + A + 1 <= 16 registers keep the AVX2 clone free of spills. The tap broadcasts are written
// out: a helper would be lowered for the baseline target first.
template <int K, int A>
[[gnu::always_inline]] inline void block_sums(const float* const* src, const float* const* taps, int count,
                                              float* const* dst, int x0) {
    Float8 acc[K][A];
    const auto* s0 = reinterpret_cast<const Unaligned8*>(src[0] + x0);
    for (int k = 0; k < K; ++k) {
        const float u = taps[k][0];
        const Float8 w = {u, u, u, u, u, u, u, u};
        for (int a = 0; a < A; ++a) acc[k][a] = w * s0[a];
    }
    for (int t = 1; t < count; ++t) {
        const auto* s = reinterpret_cast<const Unaligned8*>(src[t] + x0);
        Float8 v[A];
        for (int a = 0; a < A; ++a) v[a] = s[a];
        for (int k = 0; k < K; ++k) {
            const float u = taps[k][t];
            const Float8 w = {u, u, u, u, u, u, u, u};
            for (int a = 0; a < A; ++a) acc[k][a] += w * v[a];
        }
    }
    for (int k = 0; k < K; ++k)
        for (int a = 0; a < A; ++a) reinterpret_cast<Unaligned8*>(dst[k] + x0)[a] = acc[k][a];
}

// The outputs from x0 on, one at a time, in the same order as block_sums.
template <int K>
[[gnu::always_inline]] inline void tail_sums(const float* const* src, const float* const* taps, int count,
                                             float* const* dst, int x0, int width) {
    for (int k = 0; k < K; ++k) {
        for (int x = x0; x < width; ++x) dst[k][x] = taps[k][0] * src[0][x];
        for (int t = 1; t < count; ++t) {
            const float w = taps[k][t];
            const float* s = src[t];
            for (int x = x0; x < width; ++x) dst[k][x] += w * s[x];
        }
    }
}

// `rows` output rows, output row g from src[g .. g + count): blocks across the width outermost, so
// that the count + rows - 1 input rows of a block stay in L1 while every output row reads them
// (a whole row per output had read each input row from L2 count times).
template <int K, int A>
[[gnu::always_inline]] inline void row_sums(const float* const* src, const float* const* taps, int count,
                                            float* const* dst, int rows, int width) {
    int x0 = 0;
    for (; x0 + 8 * A <= width; x0 += 8 * A)
        for (int g = 0; g < rows; ++g) {
            float* d[K];
            for (int k = 0; k < K; ++k) d[k] = dst[k * rows + g];
            block_sums<K, A>(src + g, taps, count, d, x0);
        }
    for (int g = 0; g < rows; ++g) {
        float* d[K];
        for (int k = 0; k < K; ++k) d[k] = dst[k * rows + g];
        tail_sums<K>(src + g, taps, count, d, x0, width);
    }
}

GLASSBENCH_SIMD_CLONES
void row_sums_1(const float* const* src, const float* const* taps, int count, float* const* dst, int rows, int width) {
    row_sums<1, 4>(src, taps, count, dst, rows, width);
}

GLASSBENCH_SIMD_CLONES
void row_sums_2(const float* const* src, const float* const* taps, int count, float* const* dst, int rows, int width) {
    row_sums<2, 4>(src, taps, count, dst, rows, width);
}

GLASSBENCH_SIMD_CLONES
void row_sums_3(const float* const* src, const float* const* taps, int count, float* const* dst, int rows, int width) {
    row_sums<3, 2>(src, taps, count, dst, rows, width);
}

}  // namespace

void weighted_row_sum(const float* const* src, const float* taps, int count, float* dst, int width) {
    row_sums_1(src, &taps, count, &dst, 1, width);
}

void weighted_row_sums(const float* const* src, const float* const* taps, int kernels, int count, float* const* dst,
                       int rows, int width) {
    for (int k = 0; k < kernels; k += 3) {
        const int n = std::min(3, kernels - k);
        if (n == 3) row_sums_3(src, taps + k, count, dst + k * rows, rows, width);
        else if (n == 2) row_sums_2(src, taps + k, count, dst + k * rows, rows, width);
        else row_sums_1(src, taps + k, count, dst + k * rows, rows, width);
    }
}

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
        std::fill(padded.begin(), padded.begin() + r, row[0]);
        std::copy(row, row + width, padded.begin() + r);
        std::fill(padded.begin() + r + width, padded.end(), row[width - 1]);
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
