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

// out(x, y) = sum_k k.taps[k] * in(clamp(x + k - r), y).
void filter_rows(const std::vector<float>& in, std::vector<float>& out, int width, int height, const Kernel& k);
// out(x, y) = sum_k k.taps[k] * in(x, clamp(y + k - r)).
void filter_columns(const std::vector<float>& in, std::vector<float>& out, int width, int height, const Kernel& k);
// filter_rows with kx, then filter_columns with ky.
std::vector<float> filter_separable(const std::vector<float>& in, int width, int height, const Kernel& kx,
                                    const Kernel& ky);

}  // namespace glassbench::detail
