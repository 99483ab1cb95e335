#include "glassbench/scene/normal_map.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "glassbench/scene/scene_file.h"

namespace glassbench {

namespace {

constexpr double kPi = glm::pi<double>();
using HeightField = std::function<double(double u, double v)>;

double fract(double x) { return x - std::floor(x); }

// Height fields over the sphere's (u, v) in [0, 1]^2, periodic in u, in units of the unit
// sphere's radius. Each is smooth so its normals are well defined everywhere.
double waves(double u, double v) {
    const double x = 2.0 * kPi * u, y = kPi * v;
    return 0.012 * (std::sin(24.0 * x) + std::sin(24.0 * y + 0.5 * std::sin(6.0 * x)));
}

double bumps(double u, double v) {
    const double cu = fract(u * 32.0) - 0.5, cv = fract(v * 16.0) - 0.5;
    const double r = std::sqrt(cu * cu + cv * cv) / 0.42;
    return r < 1.0 ? 0.02 * std::pow(std::cos(0.5 * kPi * r), 2.0) : 0.0;
}

double tiles(double u, double v) {
    const double cu = fract(u * 24.0), cv = fract(v * 12.0);
    const double edge = std::min(std::min(cu, 1.0 - cu), std::min(cv, 1.0 - cv));
    const double s = std::clamp(edge / 0.12, 0.0, 1.0);
    return 0.006 * s * s * (3.0 - 2.0 * s);  // smoothstep bevel
}

double noise(double u, double v) {
    // A fixed sum of sinusoids with integer frequencies in u (so the field wraps) and pseudo-random
    // phases: deterministic, band-limited "noise".
    static const int fu[6] = {7, 13, 19, 29, 37, 53};
    static const int fv[6] = {5, 11, 17, 23, 31, 41};
    static const double phase[6] = {0.3, 2.1, 4.0, 1.2, 5.5, 3.3};
    double h = 0.0;
    for (int k = 0; k < 6; ++k)
        h += std::sin(2.0 * kPi * (fu[k] * u + (k % 2 ? 1 : -1) * fv[k] * v) + phase[k]) / (k + 2);
    return 0.004 * h;
}

const std::vector<std::pair<std::string, HeightField>>& builtins() {
    static const std::vector<std::pair<std::string, HeightField>> maps = {
        {"waves", waves}, {"bumps", bumps}, {"tiles", tiles}, {"noise", noise}};
    return maps;
}

// Tangent-space normal of a height field: normalize(-dh/dx, -dh/dy, 1) with x the arc length east
// (2 pi u) and y the arc length north (pi (1 - v)), by central differences.
glm::dvec3 height_normal(const HeightField& h, double u, double v) {
    const double e = 1e-5;
    const double dh_du = (h(u + e, v) - h(u - e, v)) / (2.0 * e);
    const double dh_dv = (h(u, v + e) - h(u, v - e)) / (2.0 * e);
    const double dh_dx = dh_du / (2.0 * kPi), dh_dy = -dh_dv / kPi;
    return glm::normalize(glm::dvec3(-dh_dx, -dh_dy, 1.0));
}

}  // namespace

SurfaceFrame sphere_frame(const glm::dvec3& n_in) {
    SurfaceFrame f;
    f.n = glm::normalize(n_in);
    f.u = 0.5 + std::atan2(f.n.z, f.n.x) / (2.0 * kPi);
    f.v = std::acos(std::clamp(f.n.y, -1.0, 1.0)) / kPi;
    const glm::dvec3 c = glm::cross(f.n, glm::dvec3(0.0, 1.0, 0.0));
    const double len = glm::length(c);
    f.t = len > 1e-12 ? c / len : glm::dvec3(1.0, 0.0, 0.0);
    f.b = glm::cross(f.t, f.n);
    return f;
}

glm::dvec3 perturb_normal(const SurfaceFrame& f, const glm::dvec3& m, double strength) {
    return glm::normalize(strength * m.x * f.t + strength * m.y * f.b + m.z * f.n);
}

NormalMap::NormalMap(int width, int height)
    : m_width(width), m_height(height), m_data(static_cast<std::size_t>(width) * height * 3, 0.0f) {}

const std::vector<std::string>& NormalMap::builtin_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& m : builtins()) n.push_back(m.first);
        return n;
    }();
    return names;
}

NormalMap NormalMap::builtin(const std::string& name, int width, int height) {
    const auto it = std::find_if(builtins().begin(), builtins().end(), [&](const auto& m) { return m.first == name; });
    if (it == builtins().end())
        throw InputError(fmt::format("unknown normal map \"{}\" (built-ins: {})", name, fmt::join(builtin_names(), ", ")));
    NormalMap map(width, height);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const glm::vec3 m(height_normal(it->second, (i + 0.5) / width, (j + 0.5) / height));
            float* p = &map.m_data[(static_cast<std::size_t>(j) * width + i) * 3];
            p[0] = m.x; p[1] = m.y; p[2] = m.z;
        }
    return map;
}

NormalMap NormalMap::from_image(const std::string& path) {
    ReadOptions options;
    options.decode = Decode::raw;
    const Image img = read_image(path, options);
    if (img.width > kMaxNormalMapSide || img.height > kMaxNormalMapSide)
        throw InputError(fmt::format("{}: normal map is {}x{} texels, above the {} per side every OpenGL 4.5 renderer takes",
                                     path, img.width, img.height, kMaxNormalMapSide));
    if (img.num_channels() < 3) throw InputError(fmt::format("{}: normal map needs 3 channels, has {}", path, img.num_channels()));
    if (count_nonfinite(img) > 0) throw InputError(path + ": normal map has NaN or infinite values");
    // Integer files encode m as 0.5 (m + 1) in [0, 1]; float files store m itself.
    const bool encoded = path.size() < 4 || (path.substr(path.size() - 4) != ".exr" && path.substr(path.size() - 4) != ".hdr");
    NormalMap map(img.width, img.height);
    for (int j = 0; j < img.height; ++j)
        for (int i = 0; i < img.width; ++i) {
            glm::dvec3 m(img.at(i, j, 0), img.at(i, j, 1), img.at(i, j, 2));
            if (encoded) m = 2.0 * m - 1.0;
            if (glm::length(m) < 1e-3 || m.z <= 0.0)
                throw InputError(fmt::format("{}: texel ({}, {}) is not a tangent-space normal (needs z > 0)", path, i, j));
            const glm::vec3 unit(glm::normalize(m));
            float* p = &map.m_data[(static_cast<std::size_t>(j) * img.width + i) * 3];
            p[0] = unit.x; p[1] = unit.y; p[2] = unit.z;
        }
    return map;
}

glm::vec3 NormalMap::texel(int i, int j) const {
    const float* p = &m_data[(static_cast<std::size_t>(j) * m_width + i) * 3];
    return {p[0], p[1], p[2]};
}

glm::vec3 NormalMap::sample(double u, double v) const {
    const double x = u * m_width - 0.5, y = v * m_height - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const float a = static_cast<float>(x - fx), b = static_cast<float>(y - fy);
    const auto at = [&](long i, long j) {
        i = ((i % m_width) + m_width) % m_width;
        j = std::clamp<long>(j, 0, m_height - 1);
        return texel(static_cast<int>(i), static_cast<int>(j));
    };
    const long i0 = static_cast<long>(fx), j0 = static_cast<long>(fy);
    const glm::vec3 top = glm::mix(at(i0, j0), at(i0 + 1, j0), a);
    const glm::vec3 bottom = glm::mix(at(i0, j0 + 1), at(i0 + 1, j0 + 1), a);
    return glm::mix(top, bottom, b);
}

std::optional<NormalMap> load_normal_map(const Scene& scene) {
    const NormalMapSettings& n = scene.material().normal_map;
    if (!n.builtin.empty()) return NormalMap::builtin(n.builtin);
    if (!n.image.empty()) return NormalMap::from_image(resolve_path(scene, n.image));
    return std::nullopt;
}

}  // namespace glassbench
