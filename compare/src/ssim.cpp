#include "glassbench/ssim.h"

#include <tbb/parallel_for.h>

#include "separable_filter.h"

namespace glassbench {

std::vector<float> ssim_map(const std::vector<float>& ref, const std::vector<float>& test, int width, int height,
                            const SsimOptions& options) {
    const detail::Kernel k = detail::gaussian_kernel(options.sigma, options.radius);
    const std::size_t n = ref.size();
    std::vector<float> xx(n), yy(n), xy(n);
    for (std::size_t i = 0; i < n; ++i) {
        xx[i] = ref[i] * ref[i];
        yy[i] = test[i] * test[i];
        xy[i] = ref[i] * test[i];
    }
    const auto mx = detail::filter_separable(ref, width, height, k, k);
    const auto my = detail::filter_separable(test, width, height, k, k);
    const auto sxx = detail::filter_separable(xx, width, height, k, k);
    const auto syy = detail::filter_separable(yy, width, height, k, k);
    const auto sxy = detail::filter_separable(xy, width, height, k, k);
    const double c1 = (options.k1 * options.dynamic_range) * (options.k1 * options.dynamic_range);
    const double c2 = (options.k2 * options.dynamic_range) * (options.k2 * options.dynamic_range);
    std::vector<float> out(n);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
        // Local (co)variances as E[xy] - E[x]E[y] (Wang et al., Eq. 14-16 with a Gaussian window).
        const double ux = mx[i], uy = my[i];
        const double vx = sxx[i] - ux * ux, vy = syy[i] - uy * uy, cxy = sxy[i] - ux * uy;
        out[i] = static_cast<float>((2 * ux * uy + c1) * (2 * cxy + c2) / ((ux * ux + uy * uy + c1) * (vx + vy + c2)));
    });
    return out;
}

}  // namespace glassbench
