// Optical glasses: refractive index from Sellmeier coefficients, n^2(l) = 1 + sum B_i l^2/(l^2 - C_i)
// with l in micrometres, for the named glasses a scene's dispersion may refer to.
// Depends on GLM.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace glassbench {

// Known names: BK7 (Schott N-BK7), F2 (Schott F2), fused_silica (Malitson 1965).
const std::vector<std::string>& glass_names();
// Index of refraction at a wavelength in nanometres; throws InputError for an unknown glass or a
// wavelength outside the coefficients' validity range (300-2500 nm).
double sellmeier_index(const std::string& glass, double wavelength_nm);
// Indices at three wavelengths (R, G, B).
glm::dvec3 sellmeier_indices(const std::string& glass, const glm::dvec3& wavelengths_nm);

}  // namespace glassbench
