// Fresnel equations and Snell's law for a smooth, non-absorbing dielectric interface: the exact s-
// and p-polarised power reflectances (Born & Wolf, Principles of Optics, 7th ed., section 1.5.2),
// total internal reflection, and the reflected and refracted directions. Inline and branch-free, so
// that the transport's loops over many interfaces vectorise with the same bits. Depends on GLM.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace glassbench {

struct FresnelTerms {
    double rs = 1.0;     // s-polarised (TE) power reflectance |r_s|^2, in [0, 1]; transmittance 1 - rs
    double rp = 1.0;     // p-polarised (TM) power reflectance |r_p|^2, in [0, 1]; transmittance 1 - rp
    double cos_t = 0.0;  // cosine of the refraction angle, in [0, 1] (0 under total internal reflection)
    bool tir = true;     // total internal reflection: no transmitted wave, rs = rp = 1
    double average() const { return 0.5 * (rs + rp); }  // reflectance for unpolarised light
};

// Reflectances at an interface from a medium of index n_i into one of index n_t, for the cosine of
// the angle of incidence cos_i in [0, 1] (clamped), with eta = n_i / n_t already divided (the
// transport keeps it per index and side). Never NaN for n_i, n_t > 0.
inline FresnelTerms fresnel_dielectric(double cos_i, double n_i, double n_t, double eta) {
    cos_i = cos_i < 0.0 ? 0.0 : (1.0 < cos_i ? 1.0 : cos_i);
    // Snell: sin t = eta sin i. sin^2 i is formed as (1 - c)(1 + c) to keep precision near grazing.
    const double sin2_t = eta * eta * (1.0 - cos_i) * (1.0 + cos_i);
    const bool tir = sin2_t >= 1.0;  // total internal reflection
    const double cos_t = std::sqrt(std::max(1.0 - sin2_t, 0.0));
    // Amplitude coefficients (Born & Wolf eq. 1.5.20a): both denominators are > 0 without TIR; under
    // TIR they are computed (a vector lane cannot skip them) and replaced by 1.
    const double rs = (n_i * cos_i - n_t * cos_t) / (n_i * cos_i + n_t * cos_t);
    const double rp = (n_t * cos_i - n_i * cos_t) / (n_t * cos_i + n_i * cos_t);
    return FresnelTerms{tir ? 1.0 : rs * rs, tir ? 1.0 : rp * rp, cos_t, tir};
}

inline FresnelTerms fresnel_dielectric(double cos_i, double n_i, double n_t) { return fresnel_dielectric(cos_i, n_i, n_t, n_i / n_t); }

// Mirror direction of the unit direction d about the unit normal n (either orientation).
inline glm::dvec3 reflect_direction(const glm::dvec3& d, const glm::dvec3& n) { return glm::normalize(d - 2.0 * glm::dot(d, n) * n); }

// Refracted unit direction (Snell's law in vector form) of the unit direction d through an interface
// whose unit normal n faces the incident side (dot(d, n) = -cos_i), with eta = n_i / n_t and cos_t
// from fresnel_dielectric. Only meaningful when there is no total internal reflection.
inline glm::dvec3 refract_direction(const glm::dvec3& d, const glm::dvec3& n, double eta, double cos_i, double cos_t) {
    return glm::normalize(eta * d + (eta * cos_i - cos_t) * n);
}

}  // namespace glassbench
