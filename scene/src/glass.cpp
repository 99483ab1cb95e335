#include "glassbench/scene/glass.h"

#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "glassbench/core/error.h"

namespace glassbench {

namespace {

struct Sellmeier {
    std::array<double, 3> b;  // dimensionless
    std::array<double, 3> c;  // micrometres squared
};

// Coefficients from the manufacturers' data sheets (Schott) and Malitson, JOSA 55 (1965) 1205.
const std::map<std::string, Sellmeier>& table() {
    static const std::map<std::string, Sellmeier> glasses = {
        {"BK7", {{1.03961212, 0.231792344, 1.01046945}, {0.00600069867, 0.0200179144, 103.560653}}},
        {"F2", {{1.34533359, 0.209073176, 0.937357162}, {0.00997743871, 0.0470450767, 111.886764}}},
        {"fused_silica", {{0.6961663, 0.4079426, 0.8974794}, {0.0684043 * 0.0684043, 0.1162414 * 0.1162414, 9.896161 * 9.896161}}},
    };
    return glasses;
}

}  // namespace

const std::vector<std::string>& glass_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& g : table()) n.push_back(g.first);
        return n;
    }();
    return names;
}

double sellmeier_index(const std::string& glass, double wavelength_nm) {
    const auto it = table().find(glass);
    if (it == table().end()) throw InputError(fmt::format("unknown glass \"{}\"", glass));
    if (!(wavelength_nm >= 300.0 && wavelength_nm <= 2500.0))
        throw InputError(fmt::format("wavelength {} nm is outside the Sellmeier range [300, 2500] nm", wavelength_nm));
    const double l2 = (wavelength_nm * 1e-3) * (wavelength_nm * 1e-3);
    double n2 = 1.0;
    for (int i = 0; i < 3; ++i) n2 += it->second.b[i] * l2 / (l2 - it->second.c[i]);
    return std::sqrt(n2);
}

glm::dvec3 sellmeier_indices(const std::string& glass, const glm::dvec3& wavelengths_nm) {
    return {sellmeier_index(glass, wavelengths_nm.x), sellmeier_index(glass, wavelengths_nm.y),
            sellmeier_index(glass, wavelengths_nm.z)};
}

}  // namespace glassbench
