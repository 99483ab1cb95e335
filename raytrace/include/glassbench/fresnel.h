// Fresnel equations and Snell's law for a smooth, non-absorbing dielectric interface: the exact s-
// and p-polarised power reflectances (Born & Wolf, Principles of Optics, 7th ed., section 1.5.2),
// total internal reflection, and the reflected and refracted directions. Depends on GLM.
#pragma once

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
// the angle of incidence cos_i in [0, 1] (clamped). Never NaN for n_i, n_t > 0.
FresnelTerms fresnel_dielectric(double cos_i, double n_i, double n_t);
// The same with eta = n_i / n_t already divided (the transport keeps it per index and side).
FresnelTerms fresnel_dielectric(double cos_i, double n_i, double n_t, double eta);

// Mirror direction of the unit direction d about the unit normal n (either orientation).
glm::dvec3 reflect_direction(const glm::dvec3& d, const glm::dvec3& n);

// Refracted unit direction (Snell's law in vector form) of the unit direction d through an interface
// whose unit normal n faces the incident side (dot(d, n) = -cos_i), with eta = n_i / n_t and cos_t
// from fresnel_dielectric. Only meaningful when there is no total internal reflection.
glm::dvec3 refract_direction(const glm::dvec3& d, const glm::dvec3& n, double eta, double cos_i, double cos_t);

}  // namespace glassbench
