// Fresnel equations and Snell's law for a smooth, non-absorbing dielectric interface: the exact s-
// and p-polarised power reflectances (Born & Wolf, Principles of Optics, 7th ed., section 1.5.2),
// total internal reflection, the reflected and refracted directions, and how one interface of the
// sphere splits the light arriving at it (split_at_interface). Inline and branch-free, so that the
// transport's loop over many interfaces vectorises and gives the bits a scalar call gives.
// Depends on GLM.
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

// c ? a : b, component by component, which the compiler turns into a vector blend (a choice between
// whole vectors it may compile as a branch).
inline glm::dvec3 choose(bool c, const glm::dvec3& a, const glm::dvec3& b) {
    return glm::dvec3(c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z);
}

// The indices on the two sides of the sphere's surface for one group of channels, and their ratios
// eta = n_i / n_t for light entering and leaving (divided once per group, not per interface).
struct InterfaceIndices {
    double outside = 1.0;    // the medium around the sphere
    double sphere = 1.0;     // the sphere
    double eta_enter = 1.0;  // outside / sphere
    double eta_leave = 1.0;  // sphere / outside
};

inline InterfaceIndices interface_indices(double outside, double sphere) {
    return InterfaceIndices{outside, sphere, outside / sphere, sphere / outside};
}

// What one interface makes of the light arriving at it: child 0 is the reflected branch, child 1 the
// transmitted one.
struct InterfaceSplit {
    bool entering = false;    // the light arrives from outside (against the geometric normal)
    bool transmits = false;   // child 1 exists: neither a mirror nor total internal reflection
    glm::dvec3 direction[2];  // each child's unit direction (child 1's is not meaningful unless it transmits)
    glm::dvec3 ws[2], wp[2];  // each child's s and p weight per channel
    bool inside[2] = {false, false};  // the child's segment runs inside the sphere
};

// Light of s and p weights ws, wp (per channel) arriving along the unit direction d at a point of
// the sphere with unit outward geometric normal ng and shading normal ns. The shading normal is
// turned to face the incident side; one that still faces away from the ray (an interpolated or
// normal-mapped normal can) is flipped to the side the ray comes from. Reflection (mirror law) and
// refraction (Snell's law, sin t = eta sin i) about it carry the incident weights times the power
// reflectance R and transmittance 1 - R of each polarisation (fresnel_dielectric; with `average`
// both take (R_s + R_p) / 2, for unpolarised light); a mirror reflects everything (R = 1) and under
// total internal reflection R = 1 with no transmitted child. The (n_t / n_i)^2 radiance factors of
// a path's two refractions cancel (camera and environment are both outside) and are left out.
// Always inlined: the transport's loop over a block of interfaces vectorises only with its body
// inline; the conditions are selects, so one vector lane computes every value the others may need.
[[gnu::always_inline]] inline InterfaceSplit split_at_interface(const glm::dvec3& d, const glm::dvec3& ng, const glm::dvec3& ns,
                                                                const glm::dvec3& ws, const glm::dvec3& wp,
                                                                const InterfaceIndices& n, bool mirror, bool average) {
    InterfaceSplit out;
    out.entering = glm::dot(d, ng) < 0.0;
    glm::dvec3 nf = choose(out.entering, ns, -ns);
    double cos_i = -glm::dot(d, nf);
    const bool away = cos_i < 0.0;
    nf = choose(away, -nf, nf);
    cos_i = away ? -cos_i : cos_i;
    const double eta = out.entering ? n.eta_enter : n.eta_leave;
    const FresnelTerms f = fresnel_dielectric(cos_i, out.entering ? n.outside : n.sphere, out.entering ? n.sphere : n.outside, eta);
    const double rs = mirror ? 1.0 : (average ? f.average() : f.rs);
    const double rp = mirror ? 1.0 : (average ? f.average() : f.rp);
    out.transmits = !(mirror || f.tir);
    out.direction[0] = reflect_direction(d, nf);
    out.direction[1] = refract_direction(d, nf, eta, cos_i, f.cos_t);
    out.ws[0] = ws * rs, out.ws[1] = ws * (1.0 - rs);
    out.wp[0] = wp * rp, out.wp[1] = wp * (1.0 - rp);
    for (int c = 0; c < 2; ++c) out.inside[c] = glm::dot(out.direction[c], ng) < 0.0;
    return out;
}

}  // namespace glassbench
