// SSIM, the structural similarity index of Wang, Bovik, Sheikh and Simoncelli ("Image Quality
// Assessment: From Error Visibility to Structural Similarity", IEEE TIP 13(4), 2004), as a
// per-pixel map on luminance. Depends on TBB (hidden).
#pragma once

#include <vector>

#include "glassbench/compare/metrics.h"

namespace glassbench {

struct SsimOptions {
    double sigma = 1.5;          // Gaussian window standard deviation, pixels (Wang et al.)
    int radius = 5;              // window half-size: 11 x 11 pixels (Wang et al.)
    double k1 = 0.01;            // C1 = (k1 L)^2
    double k2 = 0.03;            // C2 = (k2 L)^2
    double dynamic_range = 1.0;  // L, in the units of the input (linear luminance; 1 = display white)
};

// SSIM(x, y) = (2 mu_x mu_y + C1)(2 sigma_xy + C2) / ((mu_x^2 + mu_y^2 + C1)(sigma_x^2 + sigma_y^2 + C2))
// per pixel, with local statistics under the Gaussian window; edges are replicated so the map has
// the size of the input. Values in [-1, 1], 1 for identical neighbourhoods.
MapValues ssim_map(FloatView ref, FloatView test, int width, int height, const SsimOptions& options);

}  // namespace glassbench
