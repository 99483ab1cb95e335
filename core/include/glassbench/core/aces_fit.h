// The ACES filmic curve as fitted by K. Narkowicz, "ACES Filmic Tone Mapping Curve" (2015):
// f(x) = x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), a rational fit of the ACES reference
// rendering and output transforms. Shared by the 8-bit image writer (tone_map, image.h) and
// HDR-FLIP's tone mapper (compare/flip.cpp), which applies it to 0.6 x. Inline and branch-free so
// that FLIP's per-pixel loops vectorise. Depends on the standard library only.
#pragma once

#include <algorithm>

namespace glassbench {

// f(s x) clamped to [0, 1], with s folded into the coefficients (as HDR-FLIP's authors write it).
// x is capped at 1e6 so that x^2 cannot overflow: f exceeds 1 from s x = 7.24 on (the positive root
// of 0.08 y^2 - 0.56 y - 0.14), so after clamping the cap changes nothing. NaN and x <= 0 give 0.
inline float aces_fit(float x, float s = 1.0f) {
    const float k0 = s * s * 2.51f, k1 = s * 0.03f, k3 = s * s * 2.43f, k4 = s * 0.59f, k5 = 0.14f;
    const float d = x > 0 ? std::min(x, 1e6f) : 0.0f;
    return std::min(std::max((k0 * d * d + k1 * d) / (k3 * d * d + k4 * d + k5), 0.0f), 1.0f);
}

}  // namespace glassbench
