// FLIP, the perceptual difference evaluator of Andersson et al.: LDR-FLIP ("FLIP: A Difference
// Evaluator for Alternating Images", HPG 2020) and HDR-FLIP ("Visualizing Errors in Rendered High
// Dynamic Range Images", Eurographics 2021 short papers), implemented from the papers and their
// reference code (NVlabs/flip). Inputs are linear RGB planes (metrics.h). Depends on TBB (hidden).
#pragma once

#include <vector>

#include "glassbench/compare/metrics.h"

namespace glassbench {

// Pixels per degree of visual angle for a viewer at distance_m from a monitor width_m wide showing
// width_px pixels: distance * width_px / width_m * pi / 180 (FLIP paper, Section 4).
double pixels_per_degree(double distance_m, double width_m, double width_px);

struct FlipOptions {
    double pixels_per_degree = glassbench::pixels_per_degree(0.7, 0.7, 3840);  // FLIP's default: 67.02
};

// LDR-FLIP error map in [0, 1]. Inputs are linear RGB, clamped to [0, 1] (the display range).
MapValues flip_ldr(const ColourPlanes& ref, const ColourPlanes& test, const FlipOptions& options);

// The exposures HDR-FLIP evaluates: count values evenly spaced from start to stop, in stops.
struct FlipExposures {
    double start = 0;  // log2(x_max / max luminance of the reference)
    double stop = 0;   // log2(x_max / median luminance of the reference)
    int count = 2;     // max(2, ceil(stop - start))
};

// HDR-FLIP's exposure range from the reference's luminance (pixels with valid[i] == 0 skipped;
// valid may be empty). The median is taken over pixels with positive luminance so that a black
// background does not push the stop exposure to infinity; with no positive pixel the range is 0..0.
FlipExposures flip_exposure_range(const ColourPlanes& ref, const std::vector<unsigned char>& valid);

// The tone mapper of HDR-FLIP: Narkowicz's fit of ACES applied to 0.6 x, clamped to [0, 1].
float flip_tone_map(float x);

// x^y for x >= 0, as FLIP's error terms (Eq. 4-6) raise to powers: branch-free and vectorised,
// within 1e-6 of pow relative where the result is a normal float; 0^y = 0 for y > 0, x^0 = 1.
float flip_pow(float x, float y);

// HDR-FLIP: per pixel, the maximum of LDR-FLIP over the exposures, each image scaled by
// 2^exposure and tone-mapped by flip_tone_map.
MapValues flip_hdr(const ColourPlanes& ref, const ColourPlanes& test, const FlipExposures& exposures,
                            const FlipOptions& options);

}  // namespace glassbench
