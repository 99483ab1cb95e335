// The reference against an independent truth: a small double-precision tracer written here from the
// optics alone — no Embree, no cube map, no code of the renderer: its own camera, its own ray-sphere
// intersection, its own exact Fresnel with s and p carried separately, every internal bounce, and
// its own bilinear equirect lookup on a shipped environment. Both sample the same n x n sub-pixel
// centres (reference.sampling "grid"), so what remains between them is precision, not sampling.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "glassbench/core/image.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/scene.h"

namespace glassbench {
namespace {

using glm::dvec3;
constexpr double kPi = 3.14159265358979323846;

// The environment as the scene format defines it (docs/conventions.md): texels of an equirect,
// negative lossy-compression noise clamped to 0, u = 0.5 + atan2(z, x)/(2 pi) wrapping,
// v = acos(y)/pi clamping, texel centres at (i + 0.5)/W, rotated by rotation_deg about +Y.
struct Equirect {
    Image image;
    double rotation_deg = 0.0;

    dvec3 texel(long i, long j) const {
        i = ((i % image.width) + image.width) % image.width;
        j = std::max(0L, std::min<long>(j, image.height - 1));
        dvec3 t;
        for (int c = 0; c < 3; ++c) t[c] = std::max(0.0f, image.at(int(i), int(j), c));
        return t;
    }
    dvec3 radiance(dvec3 d) const {
        const double a = -rotation_deg * kPi / 180.0;  // world to environment: R_y(-deg)
        d = glm::normalize(dvec3(std::cos(a) * d.x + std::sin(a) * d.z, d.y, -std::sin(a) * d.x + std::cos(a) * d.z));
        const double u = 0.5 + std::atan2(d.z, d.x) / (2.0 * kPi), v = std::acos(std::max(-1.0, std::min(1.0, d.y))) / kPi;
        const double x = u * image.width - 0.5, y = v * image.height - 0.5;
        const double fx = std::floor(x), fy = std::floor(y), a0 = x - fx, b0 = y - fy;
        const long i = static_cast<long>(fx), j = static_cast<long>(fy);
        return (1 - b0) * ((1 - a0) * texel(i, j) + a0 * texel(i + 1, j)) + b0 * ((1 - a0) * texel(i, j + 1) + a0 * texel(i + 1, j + 1));
    }
};

struct Tracer {
    const Equirect& env;
    double n_out, n_in;  // outside and sphere indices
    dvec3 center{0.0};
    double radius = 1.0;

    // Far or near root of |o + t d - c| = r beyond a small offset; negative if none.
    double hit(const dvec3& o, const dvec3& d, bool inside) const {
        const dvec3 f = o - center;
        const double b = glm::dot(f, d), c = glm::dot(f, f) - radius * radius, disc = b * b - c;
        if (disc < 0.0) return -1.0;
        const double t = inside ? -b + std::sqrt(disc) : -b - std::sqrt(disc);
        return t > 1e-9 ? t : -1.0;
    }

    // Radiance along (o, d) with s and p throughput (ws, wp): every branch followed until its
    // weight is below 1e-13 (what is dropped is at most that per branch, far below the 2e-4 bound).
    double trace(const dvec3& o, const dvec3& d, double ws, double wp, bool inside, int ch, int depth) const {
        if (0.5 * (ws + wp) < 1e-13 || depth > 100000) return 0.0;
        const double t = hit(o, d, inside);
        if (t < 0.0) return 0.5 * (ws + wp) * env.radiance(d)[ch];
        const dvec3 p = o + t * d, n = glm::normalize(p - center);
        const dvec3 m = inside ? -n : n;  // faces the incident ray
        const double n1 = inside ? n_in : n_out, n2 = inside ? n_out : n_in, eta = n1 / n2;
        const double ci = -glm::dot(d, m), s2 = eta * eta * (1.0 - ci * ci);
        const dvec3 r = d + 2.0 * ci * m;
        if (s2 >= 1.0) return trace(p, r, ws, wp, inside, ch, depth + 1);  // total internal reflection
        const double ct = std::sqrt(1.0 - s2);
        const double rs = std::pow((n1 * ci - n2 * ct) / (n1 * ci + n2 * ct), 2);  // Fresnel, s
        const double rp = std::pow((n2 * ci - n1 * ct) / (n2 * ci + n1 * ct), 2);  // Fresnel, p
        const dvec3 tr = eta * d + (eta * ci - ct) * m;
        return trace(p, r, ws * rs, wp * rp, inside, ch, depth + 1) +
               trace(p, glm::normalize(tr), ws * (1 - rs), wp * (1 - rp), !inside, ch, depth + 1);
    }
};

// The pinhole camera of the scene format: forward to the target, right = forward x up, pixel
// (x, y) continuous with row 0 at the top, the vertical field of view fov_y.
dvec3 camera_ray(const CameraSettings& c, double x, double y) {
    const dvec3 f = glm::normalize(c.target - c.eye), r = glm::normalize(glm::cross(f, c.up)), u = glm::cross(r, f);
    const double t = std::tan(c.fov_y * kPi / 360.0), aspect = double(c.width) / c.height;
    return glm::normalize(f + (2.0 * x / c.width - 1.0) * t * aspect * r + (1.0 - 2.0 * y / c.height) * t * u);
}

struct Case {
    const char* name;
    const char* file;
    double ior, ior_outside, rotation_deg;
};

class IndependentTruth : public ::testing::TestWithParam<Case> {};

TEST_P(IndependentTruth, ReferenceWithSourceEnvironmentAgreesWithAnIndependentTracer) {
    const Case k = GetParam();
    Scene scene;
    scene.source = "<test>";
    scene.base_dir = GLASSBENCH_SOURCE_DIR "/assets";
    scene.camera.width = scene.camera.height = 64;
    scene.environment.kind = EnvironmentKind::equirect;
    scene.environment.equirect = std::string("env/") + k.file;
    scene.environment.rotation_deg = k.rotation_deg;
    scene.material().ior = k.ior;
    scene.material().ior_outside = k.ior_outside;
    scene.reference.spp = 4;
    scene.reference.sampling = PixelSampling::grid;
    const Environment env = Environment::load(scene);
    const ReferenceImage ref = ReferenceRenderer(scene, env).render();

    Equirect eq{read_image(std::string(GLASSBENCH_SOURCE_DIR) + "/assets/env/" + k.file), k.rotation_deg};
    const Tracer tracer{eq, k.ior_outside, k.ior};
    double sum_abs = 0.0, sum_ref = 0.0, sum_truth = 0.0;
    const int n = 2;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int ch = 0; ch < 3; ++ch) {
                double truth = 0.0;
                for (int s = 0; s < n * n; ++s) {
                    const dvec3 d = camera_ray(scene.camera, x + (s % n + 0.5) / n, y + (s / n + 0.5) / n);
                    truth += tracer.trace(scene.camera.eye, d, 1.0, 1.0, false, ch, 0) / (n * n);
                }
                const double r = ref.image.at(x, y, ch);
                sum_abs += std::abs(r - truth);
                sum_ref += r;
                sum_truth += truth;
            }
    const double mean_abs = sum_abs / (64.0 * 64.0 * 3.0);
    // The same sample points on both sides, so the difference is precision alone: float texel
    // weights and float pixels (~1e-7 relative of radiances up to ~25 under the sun), the
    // lookup's polynomial atan2 (1e-11 rad) and the 1e-7 weight cut. The floor is 2e-4 for
    // a converged render; with identical samples 1e-5 holds with a wide margin (measured ~1e-6).
    EXPECT_LT(mean_abs, 1e-5) << k.name;
    EXPECT_NEAR(sum_ref / sum_truth, 1.0, 1e-5) << k.name;
}

INSTANTIATE_TEST_SUITE_P(Shipped, IndependentTruth,
                         ::testing::Values(Case{"courtyard_glass", "courtyard.exr", 1.5, 1.0, 0.0},
                                           Case{"forest_crown_glass_rotated", "forest.exr", 1.52, 1.0003, 37.0},
                                           Case{"studio_bubble", "studio.exr", 1.0, 1.33, 0.0}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace glassbench
