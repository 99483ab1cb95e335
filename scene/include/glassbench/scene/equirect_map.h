// Equirect map: a lat-long RGB image looked up bilinearly on its own texels, with no resampling —
// the environment exactly as the scene gives it, which the reference samples by default. The
// convention (docs/conventions.md): u = 0.5 + atan2(d.z, d.x)/(2 pi), v = acos(d.y)/pi from the
// top row, texel centres at ((i + 0.5)/W, (j + 0.5)/H), u wraps across the seam, v clamps at the
// poles. Depends on image.h and GLM.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "glassbench/core/image.h"

namespace glassbench {

class EquirectMap {
public:
    EquirectMap() = default;
    // The first three channels of `image` (R, G, B), which must be at least 1x1.
    explicit EquirectMap(const Image& image);

    int width() const { return m_width; }
    int height() const { return m_height; }
    float max_value() const { return m_max; }  // largest texel value
    std::size_t bytes() const { return m_texels.size() * sizeof(float); }

    // Bilinear lookup in direction d (not necessarily unit, finite and non-zero), the convention
    // above in double precision with the C library's atan2 and acos: the plain formula.
    glm::vec3 sample(const glm::dvec3& direction) const;
    // sample(directions[k]) into out[k] for k < n, in loops the compiler vectorises: atan2 is a
    // polynomial (|error| <= 1e-11 rad, equirect_map.cpp), so the texel coordinates agree with
    // sample()'s to about 1e-9 texels. Both read a non-finite or zero direction as (1, 0, 0).
    void sample_many(const glm::dvec3* directions, std::size_t n, glm::vec3* out) const;

private:
    int m_width = 0;
    int m_height = 0;
    float m_max = 0.0f;
    std::vector<float> m_texels;  // RGB, row-major, row 0 at v = 0 (+Y)
};

// The bilinear lookup of both: texel coordinates (u, v) on a width x height map whose texels are
// `stride` floats apart (RGB first), u wrapping and v clamping.
glm::vec3 equirect_bilinear(const float* texels, int stride, int width, int height, double u, double v);

// atan2(y, x) in radians, branch-free (range reduction to [0, tan(pi/8)] and a degree-13 odd
// polynomial fitted on Chebyshev nodes), |error| <= 1e-11; atan2(0, 0) = 0 and a signed zero counts
// as +0 (so atan2(-0, -1) is +pi). The tuned lookup's
// atan2, exposed so that a test can hold it to std::atan2.
double polynomial_atan2(double y, double x);

}  // namespace glassbench
