// Separable convolution of float planes with replicated edges (the padding FLIP's reference code
// uses), parallel over rows with TBB. Internal to the compare module.
#pragma once

#include <vector>

namespace glassbench::detail {

// A 1D kernel of odd size 2*radius+1; taps[radius] is the centre.
struct Kernel {
    int radius = 0;
    std::vector<float> taps;
};

// Normalised 1D Gaussian exp(-x^2 / (2 sigma^2)) sampled at integer x in [-radius, radius].
Kernel gaussian_kernel(double sigma, int radius);

// dst[x] = sum_t taps[t] * src[t][x] for x < width, t < count, the taps accumulated in order (the
// inner loop of both passes, shared with FLIP's row-streaming pipeline).
void weighted_row_sum(const float* const* src, const float* taps, int count, float* dst, int width);
// The same for several kernels of one size and several output rows: dst[k * rows + g] from taps[k]
// and src[g .. g + count). Each input row is read once for every kernel and output row that uses
// it; the results equal weighted_row_sum's bit for bit.
void weighted_row_sums(const float* const* src, const float* const* taps, int kernels, int count, float* const* dst,
                       int rows, int width);

// out(x, y) = sum_k k.taps[k] * in(clamp(x + k - r), y); in and out are width*height, distinct.
void filter_rows(const float* in, float* out, int width, int height, const Kernel& k);
// out(x, y) = sum_k k.taps[k] * in(x, clamp(y + k - r)); in and out distinct.
void filter_columns(const float* in, float* out, int width, int height, const Kernel& k);
// filter_rows with kx into tmp, then filter_columns with ky into out; out may be in (in is read
// only by the rows pass), tmp must differ from both.
void filter_separable(const float* in, float* out, float* tmp, int width, int height, const Kernel& kx,
                      const Kernel& ky);

}  // namespace glassbench::detail
