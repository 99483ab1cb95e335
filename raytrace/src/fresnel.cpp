#include "glassbench/fresnel.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glassbench {

FresnelTerms fresnel_dielectric(double cos_i, double n_i, double n_t) { return fresnel_dielectric(cos_i, n_i, n_t, n_i / n_t); }

FresnelTerms fresnel_dielectric(double cos_i, double n_i, double n_t, double eta) {
    cos_i = std::clamp(cos_i, 0.0, 1.0);
    // Snell: sin t = eta sin i. sin^2 i is formed as (1 - c)(1 + c) to keep precision near grazing.
    const double sin2_t = eta * eta * (1.0 - cos_i) * (1.0 + cos_i);
    FresnelTerms f;
    if (sin2_t >= 1.0) return f;  // total internal reflection
    f.tir = false;
    f.cos_t = std::sqrt(1.0 - sin2_t);
    // Amplitude coefficients (Born & Wolf eq. 1.5.20a): both denominators are > 0 without TIR.
    const double rs = (n_i * cos_i - n_t * f.cos_t) / (n_i * cos_i + n_t * f.cos_t);
    const double rp = (n_t * cos_i - n_i * f.cos_t) / (n_t * cos_i + n_i * f.cos_t);
    f.rs = rs * rs;
    f.rp = rp * rp;
    return f;
}

glm::dvec3 reflect_direction(const glm::dvec3& d, const glm::dvec3& n) {
    return glm::normalize(d - 2.0 * glm::dot(d, n) * n);
}

glm::dvec3 refract_direction(const glm::dvec3& d, const glm::dvec3& n, double eta, double cos_i, double cos_t) {
    return glm::normalize(eta * d + (eta * cos_i - cos_t) * n);
}

}  // namespace glassbench
