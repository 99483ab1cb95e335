#include "glassbench/scene/environment.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>
#include <tbb/parallel_for.h>

#include "glassbench/core/error.h"
#include "glassbench/scene/scene_file.h"

namespace glassbench {

namespace {

constexpr double kPi = glm::pi<double>();
// Lossy EXR compression (DWAA/DWAB, B44) leaves small negative values near black; they are clamped
// to 0. Anything below this is not compression noise but a broken file, and is rejected.
constexpr float kNegativeTolerance = -0.05f;

// Rejects non-finite and strongly negative texels, clamps the rest to >= 0 and records what it did.
void sanitize(Image& image, const std::string& path, EnvironmentReport& report) {
    const std::size_t bad = count_nonfinite(image);
    if (bad > 0) throw InputError(fmt::format("{}: {} texel value(s) are NaN or infinite", path, bad));
    for (float& v : image.pixels) {
        report.min_value = std::min(report.min_value, v);
        report.max_value = std::max(report.max_value, v);
        if (v > kMaxRadiance)
            throw InputError(fmt::format("{}: texel value {} exceeds the largest radiance accepted, {}", path, v, kMaxRadiance));
        if (v < kNegativeTolerance)
            throw InputError(fmt::format("{}: texel value {} is negative (below {}): not a radiance", path, v, kNegativeTolerance));
        if (v < 0.0f) { v = 0.0f; ++report.clamped_negative; }
    }
}

Image read_rgb(const std::string& path, EnvironmentReport& report) {
    Image img = read_image(path);
    if (img.num_channels() < 3)
        throw InputError(fmt::format("{}: needs 3 colour channels, has {}", path, img.num_channels()));
    const bool named = img.channel_index("R") >= 0 && img.channel_index("G") >= 0 && img.channel_index("B") >= 0;
    img = named ? img.select({"R", "G", "B"}) : img.select({img.channels[0], img.channels[1], img.channels[2]});
    sanitize(img, path, report);
    return img;
}

CubeMap faces_to_cube(const Scene& scene, EnvironmentReport& report) {
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        const std::string path = resolve_path(scene, scene.environment.faces[f]);
        faces[f] = read_rgb(path, report);
        if (faces[f].width != faces[f].height)
            throw InputError(fmt::format("{}: cube face must be square, is {}x{}", path, faces[f].width, faces[f].height));
        if (faces[f].width != faces[0].width)
            throw InputError(fmt::format("{}: cube face is {}x{} but the +X face is {}x{}: all six must match", path,
                                         faces[f].width, faces[f].height, faces[0].width, faces[0].height));
    }
    CubeMap cube(faces[0].width);
    for (int f = 0; f < 6; ++f) std::copy(faces[f].pixels.begin(), faces[f].pixels.end(), cube.face_data(f).begin());
    return cube;
}

// Fills every texel with the mean of `ss`^2 evaluations spread over its square on the face.
template <typename Fn>
CubeMap build_cube(int size, int ss, const Fn& radiance) {
    CubeMap cube(size);
    tbb::parallel_for(0, 6 * size, [&](int row) {
        const int f = row / size, j = row % size;
        for (int i = 0; i < size; ++i) {
            glm::dvec3 sum(0.0);
            for (int b = 0; b < ss; ++b)
                for (int a = 0; a < ss; ++a) {
                    const double s = (i + (a + 0.5) / ss) / size, t = (j + (b + 0.5) / ss) / size;
                    sum += glm::dvec3(radiance(glm::normalize(face_direction(f, s, t))));
                }
            cube.set_texel(f, i, j, glm::vec3(sum / double(ss * ss)));
        }
    });
    return cube;
}

glm::mat3 rotation_about_y(double deg) {
    // world_to_env rotates by -deg so that an environment feature at e appears at R_y(deg) e.
    const double a = glm::radians(-deg);
    const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
    return glm::mat3(glm::vec3(c, 0.0f, -s), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(s, 0.0f, c));
}

}  // namespace

Environment::Environment(CubeMap cube, double rotation_deg)
    : m_cube(std::move(cube)), m_rotation_deg(rotation_deg), m_world_to_env(rotation_about_y(rotation_deg)) {}

void Environment::radiance_many(const glm::vec3* directions, std::size_t n, glm::vec3* out) const {
    for (std::size_t k = 0; k < n; ++k) out[k] = m_world_to_env * directions[k];
    m_cube.sample_many(out, n, out);
}

Environment Environment::load(const Scene& scene) {
    const auto& e = scene.environment;
    EnvironmentReport report;
    CubeMap cube;
    switch (e.kind) {
    case EnvironmentKind::equirect: {
        const Image equirect = read_rgb(resolve_path(scene, e.equirect), report);
        report.equirect_width = equirect.width;
        report.equirect_height = equirect.height;
        cube = equirect_to_cube(equirect, e.face_size);
        break;
    }
    case EnvironmentKind::faces: cube = faces_to_cube(scene, report); break;
    case EnvironmentKind::procedural: cube = procedural_to_cube(e.procedural, e.face_size); break;
    case EnvironmentKind::constant: {
        const glm::vec3 c(e.constant);
        cube = build_cube(e.face_size, 1, [&](const glm::dvec3&) { return c; });
        break;
    }
    }
    Environment env(std::move(cube), e.rotation_deg);
    env.m_report = report;
    return env;
}

glm::dvec2 direction_to_equirect(const glm::dvec3& d) {
    const glm::dvec3 n = glm::normalize(d);
    return {0.5 + std::atan2(n.z, n.x) / (2.0 * kPi), std::acos(std::clamp(n.y, -1.0, 1.0)) / kPi};
}

glm::dvec3 equirect_to_direction(double u, double v) {
    const double phi = (u - 0.5) * 2.0 * kPi, theta = v * kPi;
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

glm::vec3 sample_equirect(const Image& img, double u, double v) {
    const double x = u * img.width - 0.5, y = v * img.height - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const float a = static_cast<float>(x - fx), b = static_cast<float>(y - fy);
    const auto texel = [&](long i, long j) {
        i = ((i % img.width) + img.width) % img.width;
        j = std::clamp<long>(j, 0, img.height - 1);
        return glm::vec3(img.at(int(i), int(j), 0), img.at(int(i), int(j), 1), img.at(int(i), int(j), 2));
    };
    const long i0 = static_cast<long>(fx), j0 = static_cast<long>(fy);
    const glm::vec3 top = glm::mix(texel(i0, j0), texel(i0 + 1, j0), a);
    const glm::vec3 bottom = glm::mix(texel(i0, j0 + 1), texel(i0 + 1, j0 + 1), a);
    return glm::mix(top, bottom, b);
}

CubeMap equirect_to_cube(const Image& equirect, int face_size, int supersample) {
    return build_cube(face_size, supersample, [&](const glm::dvec3& d) {
        const glm::dvec2 uv = direction_to_equirect(d);
        return sample_equirect(equirect, uv.x, uv.y);
    });
}

CubeMap procedural_to_cube(ProceduralEnv kind, int face_size, int supersample) {
    return build_cube(face_size, supersample, [&](const glm::dvec3& d) { return procedural_radiance(kind, d); });
}

namespace {

// Sky: a blue gradient from the horizon up, a sun disk, and a checkered ground plane y = -1 whose
// contrast fades with distance (so the horizon does not alias), all in linear RGB.
glm::vec3 sky_radiance(const glm::dvec3& d) {
    const glm::dvec3 sun_dir = glm::normalize(glm::dvec3(0.45, 0.55, 0.70));
    const double sun_cos = glm::dot(d, sun_dir);
    const double sun_radius = glm::radians(3.0), sun_edge = glm::radians(0.5);
    const double angle = std::acos(std::clamp(sun_cos, -1.0, 1.0));
    const double sun = std::clamp((sun_radius + sun_edge - angle) / sun_edge, 0.0, 1.0);
    glm::dvec3 c;
    if (d.y >= 0.0) {
        const double h = std::pow(d.y, 0.5);
        c = glm::mix(glm::dvec3(0.85, 0.90, 1.00), glm::dvec3(0.15, 0.35, 0.85), h);
    } else {
        const double k = -1.0 / d.y;
        const double px = d.x * k, pz = d.z * k;
        const bool odd = (static_cast<long long>(std::floor(px)) + static_cast<long long>(std::floor(pz))) & 1;
        const double fade = std::exp(-std::sqrt(px * px + pz * pz) / 12.0);
        const double grey = 0.35;
        const double check = odd ? 0.8 : 0.06;
        const double g = grey + (check - grey) * fade;
        c = glm::dvec3(g, g * 0.95, g * 0.85);
    }
    c += sun * glm::dvec3(40.0, 36.0, 30.0);
    return glm::vec3(c);
}

}  // namespace

glm::vec3 procedural_radiance(ProceduralEnv kind, const glm::dvec3& direction) {
    const glm::dvec3 d = glm::normalize(direction);
    if (kind == ProceduralEnv::direction) return glm::vec3(0.5 * (d + 1.0));
    return sky_radiance(d);
}

Image cube_to_equirect(const CubeMap& cube, int width) {
    if (width < 2) throw InputError("equirect width must be >= 2");
    const int height = width / 2;
    Image out(width, height, {"R", "G", "B"});
    tbb::parallel_for(0, height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            const glm::vec3 c = cube.sample(glm::vec3(equirect_to_direction((x + 0.5) / width, (y + 0.5) / height)));
            for (int k = 0; k < 3; ++k) out.at(x, y, k) = c[k];
        }
    });
    return out;
}

std::array<Image, 6> cube_to_face_images(const CubeMap& cube) {
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[f] = Image(cube.size(), cube.size(), {"R", "G", "B"});
        faces[f].pixels.assign(cube.face_data(f).begin(), cube.face_data(f).end());
    }
    return faces;
}

const std::array<const char*, 6>& face_suffixes() {
    static const std::array<const char*, 6> names = {"px", "nx", "py", "ny", "pz", "nz"};
    return names;
}

}  // namespace glassbench
