#include "glassbench/compare/ssim.h"

#include <tbb/parallel_for.h>

#include "separable_filter.h"

namespace glassbench {

MapValues ssim_map(FloatView ref, FloatView test, int width, int height, const SsimOptions& options) {
    const detail::Kernel k = detail::gaussian_kernel(options.sigma, options.radius);
    const std::size_t n = ref.size();
    // (Co)variances are shift-invariant: computing them on values minus the reference's mean keeps
    // E[x^2] - E[x]^2 from cancelling catastrophically in float where the image is bright and flat.
    double offset = 0;
    for (float v : ref) offset += v;
    const float c = static_cast<float>(offset / static_cast<double>(n));
    MapValues xs(n), ys(n), xx(n), yy(n), xy(n), tmp(n), mx(n), my(n), sxx(n), syy(n), sxy(n);
    for (std::size_t i = 0; i < n; ++i) {
        xs[i] = ref[i] - c;
        ys[i] = test[i] - c;
        xx[i] = xs[i] * xs[i];
        yy[i] = ys[i] * ys[i];
        xy[i] = xs[i] * ys[i];
    }
    for (auto [in, out] : {std::pair{&xs, &mx}, {&ys, &my}, {&xx, &sxx}, {&yy, &syy}, {&xy, &sxy}})
        detail::filter_separable(in->data(), out->data(), tmp.data(), width, height, k, k);
    const double c1 = (options.k1 * options.dynamic_range) * (options.k1 * options.dynamic_range);
    const double c2 = (options.k2 * options.dynamic_range) * (options.k2 * options.dynamic_range);
    MapValues out(n);
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
        // Local (co)variances as E[xy] - E[x]E[y] (Wang et al., Eq. 14-16 with a Gaussian window).
        const double sx = mx[i], sy = my[i], ux = sx + c, uy = sy + c;
        const double vx = sxx[i] - sx * sx, vy = syy[i] - sy * sy, cxy = sxy[i] - sx * sy;
        out[i] = static_cast<float>((2 * ux * uy + c1) * (2 * cxy + c2) / ((ux * ux + uy * uy + c1) * (vx + vy + c2)));
    });
    return out;
}

}  // namespace glassbench
