// The reference against an independent closed-form sphere solver (no Embree, double precision): for
// a ray with impact parameter b = r sin(theta_i), Snell's law and Fresnel's sine and tangent laws
// alone give the direction and the s/p weights of the k-th outgoing ray.
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "glassbench/scene/environment.h"
#include "glassbench/raytrace/reference.h"
#include "test_scenes.h"

namespace glassbench {
namespace {

constexpr double kPi = glm::pi<double>();

struct Outgoing {
    glm::dvec3 direction;
    double ws, wp;
    int order;  // internal segments
};

struct ClosedForm {
    bool hit = false;
    std::vector<Outgoing> rays;
    double tail = 0.0;
};

// Fresnel's laws of sines and tangents (Born & Wolf eq. 1.5.21): amplitudes from the two angles only.
void fresnel_sine_tangent(double ti, double tt, double n1, double n2, double& rs, double& rp) {
    if (ti < 1e-7) {  // normal incidence: the laws are 0/0; their limit is (n1 - n2)/(n1 + n2)
        rs = rp = (n1 - n2) / (n1 + n2);
        return;
    }
    rs = -std::sin(ti - tt) / std::sin(ti + tt);
    rp = std::tan(ti - tt) / std::tan(ti + tt);
}

// Every internal chord of a sphere subtends the same angle, so a path with k internal segments
// leaves at deviation phi_0 = -(pi - 2 ti) (external reflection) or
// phi_k = 2 (ti - tt) + (k - 1)(pi - 2 tt), rotating d in its plane with the centre, towards the
// centre for positive phi. The weights: R at entry; T R'^(k-1) T' with a chord of 2 r cos(tt) each.
// The tree is cut as the renderer documents: a branch below min_weight (mean of s and p) or
// arriving at interface max_depth + 1 goes to the tail.
ClosedForm closed_form(const Ray& ray, double radius, double n_out, double n_in, double sigma, bool average,
                       int max_depth, double min_weight) {
    ClosedForm out;
    const glm::dvec3 f = ray.origin;  // the sphere is at the origin
    const double b = glm::dot(f, ray.direction);
    const glm::dvec3 perp = f - b * ray.direction;  // from the ray's closest point to the centre, negated
    const double impact = glm::length(perp);
    if (impact >= radius || b >= 0.0) return out;
    out.hit = true;
    const double ti = std::asin(impact / radius);
    // Through the centre the plane is arbitrary (every deviation is 0 or pi there).
    const glm::dvec3 toward = impact > 0.0 ? -perp / impact : glm::normalize(glm::cross(ray.direction, glm::dvec3(0.0, 1.0, 0.0)));
    const auto rotate = [&](double phi) { return std::cos(phi) * ray.direction + std::sin(phi) * toward; };
    const double sin_t = n_out / n_in * std::sin(ti);
    double rs, rp;
    if (sin_t >= 1.0) {
        out.rays.push_back({rotate(-(kPi - 2.0 * ti)), 1.0, 1.0, 0});
        return out;
    }
    const double tt = std::asin(sin_t);
    fresnel_sine_tangent(ti, tt, n_out, n_in, rs, rp);
    double Rs = rs * rs, Rp = rp * rp;
    double is, ip;  // internal reflectances, from the laws applied on the inside
    fresnel_sine_tangent(tt, ti, n_in, n_out, is, ip);
    double Is = is * is, Ip = ip * ip;
    if (average) Rs = Rp = 0.5 * (Rs + Rp), Is = Ip = 0.5 * (Is + Ip);
    const double absorb = std::exp(-sigma * 2.0 * radius * std::cos(tt));
    const auto keep = [&](double s, double p) {
        if (0.5 * (s + p) >= min_weight) return true;
        out.tail += 0.5 * (s + p);
        return false;
    };
    if (keep(Rs, Rp)) out.rays.push_back({rotate(-(kPi - 2.0 * ti)), Rs, Rp, 0});
    double s = 1.0 - Rs, p = 1.0 - Rp;  // inside, about to cross chord 1
    if (!keep(s, p)) return out;
    for (int k = 1;; ++k) {
        s *= absorb, p *= absorb;  // arrived at interface k + 1
        if (k + 1 > max_depth) {
            out.tail += 0.5 * (s + p);
            return out;
        }
        if (keep(s * (1.0 - Is), p * (1.0 - Ip)))
            out.rays.push_back({rotate(2.0 * (ti - tt) + (k - 1) * (kPi - 2.0 * tt)), s * (1.0 - Is), p * (1.0 - Ip), k});
        s *= Is, p *= Ip;
        if (!keep(s, p)) return out;
    }
}

struct Case {
    const char* name;
    glm::dvec3 ior;
    double ior_outside;
    double sigma;
    Polarization polarization;
};

Scene case_scene(const Case& c) {
    Scene s = test::small_scene(40, 40);
    s.material().ior_outside = c.ior_outside;
    s.material().ior = c.ior.x;
    if (c.ior.x != c.ior.y || c.ior.y != c.ior.z) s.material().dispersion = c.ior;
    s.material().absorption = glm::dvec3(c.sigma);
    s.material().polarization = c.polarization;
    s.reference.min_weight = 1e-9;
    s.reference.max_depth = 200;
    return s;
}

const Case kCases[] = {
    {"crown glass", glm::dvec3(1.52), 1.0003, 0.0, Polarization::exact},
    {"water", glm::dvec3(1.33), 1.0, 0.0, Polarization::exact},
    {"diamond", glm::dvec3(2.42), 1.0, 0.0, Polarization::exact},
    {"air bubble in water (ior < outside)", glm::dvec3(1.0), 1.33, 0.0, Polarization::exact},
    {"glass, averaged polarisation", glm::dvec3(1.52), 1.0, 0.0, Polarization::average},
    {"absorbing glass", glm::dvec3(1.6), 1.0, 0.7, Polarization::exact},
    {"dispersion", glm::dvec3(1.50, 1.53, 1.58), 1.0, 0.0, Polarization::exact},
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ClosedFormSphere : public ::testing::TestWithParam<Case> {};

TEST_P(ClosedFormSphere, EveryOutgoingRayMatchesDirectionAndWeights) {
    const Case c = GetParam();
    const Scene scene = case_scene(c);
    const Environment env = Environment::load(scene);
    const ReferenceRenderer renderer(scene, env);
    const glm::dvec3 ior = scene.material().channel_ior();
    // Impact parameters from the centre to within 1e-6 of the rim (grazing incidence).
    for (double x : {0.0, 0.1, 0.37, 0.62, 0.8, 0.93, 0.99, 0.9999, 0.999999}) {
        // From distance 4 at angle asin(x / 4) off the centre: impact parameter x, plane tilted 0.3 rad.
        const double a = std::asin(x / 4.0);
        const Ray ray{glm::dvec3(0.0, 0.0, 4.0), glm::dvec3(std::sin(a) * std::cos(0.3), std::sin(a) * std::sin(0.3), -std::cos(a))};
        const RayTree tree = renderer.trace(ray);
        for (int ch = 0; ch < 3; ++ch) {
            const ClosedForm cf = closed_form(ray, 1.0, c.ior_outside, ior[ch], c.sigma, c.polarization == Polarization::average,
                                              scene.reference.max_depth, scene.reference.min_weight);
            ASSERT_EQ(cf.hit, tree.hit);
            std::map<int, const PathLeaf*> by_order;
            for (const PathLeaf& l : tree.leaves)
                if (l.order >= 0 && (l.weight_s[ch] > 0.0 || l.weight_p[ch] > 0.0)) by_order[l.order] = &l;
            ASSERT_EQ(by_order.size(), cf.rays.size()) << c.name << " x=" << x << " channel " << ch;
            for (const Outgoing& o : cf.rays) {
                const PathLeaf& l = *by_order.at(o.order);
                // Both sides are double precision; 1e-9 leaves room for the ~200 rotations of long paths.
                EXPECT_NEAR(glm::length(l.direction - o.direction), 0.0, 1e-9) << c.name << " x=" << x << " k=" << o.order;
                EXPECT_NEAR(l.weight_s[ch], o.ws, 1e-12 + 1e-9 * o.ws) << c.name << " x=" << x << " k=" << o.order;
                EXPECT_NEAR(l.weight_p[ch], o.wp, 1e-12 + 1e-9 * o.wp) << c.name << " x=" << x << " k=" << o.order;
            }
        }
    }
}

TEST_P(ClosedFormSphere, EveryPixelAgreesToOnePartIn1e5) {
    const Case c = GetParam();
    const Scene scene = case_scene(c);
    const Environment env = Environment::load(scene);
    const ReferenceRenderer renderer(scene, env);
    const ReferenceImage ref = renderer.render();
    const Camera& cam = renderer.camera();
    const glm::dvec3 ior = scene.material().channel_ior();
    int sphere_pixels = 0;
    for (int y = 0; y < cam.height(); ++y)
        for (int x = 0; x < cam.width(); ++x) {
            const Ray ray = cam.ray(x + 0.5, y + 0.5);
            glm::dvec3 expected(0.0);
            for (int ch = 0; ch < 3; ++ch) {
                const ClosedForm cf = closed_form(ray, 1.0, c.ior_outside, ior[ch], c.sigma, c.polarization == Polarization::average,
                                                  scene.reference.max_depth, scene.reference.min_weight);
                if (!cf.hit) expected[ch] = env.radiance(ray.direction, scene.reference.environment)[ch];
                for (const Outgoing& o : cf.rays) expected[ch] += 0.5 * (o.ws + o.wp) * env.radiance(o.direction, scene.reference.environment)[ch];
                sphere_pixels += (cf.hit && ch == 0) ? 1 : 0;
            }
            // Relative to the pixel's brightest channel: the image is float (6e-8) and the
            // environment is looked up in float, the rest is double precision.
            const double scale = std::max(expected.x, std::max(expected.y, expected.z));
            for (int ch = 0; ch < 3; ++ch)
                ASSERT_NEAR(ref.image.at(x, y, ch), expected[ch], 1e-5 * scale) << c.name << " pixel " << x << "," << y << " channel " << ch;
        }
    EXPECT_GT(sphere_pixels, 900);  // the sphere covers most of the 40x40 image
}

INSTANTIATE_TEST_SUITE_P(Ior, ClosedFormSphere, ::testing::ValuesIn(kCases), [](const auto& info) {
    std::string n = info.param.name;
    std::replace_if(n.begin(), n.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
    return n;
});

TEST(ClosedFormMirror, ChromeSphereReflectsEveryRayOnceWithWeightOne) {
    Scene scene = test::small_scene(24, 24);
    scene.material().kind = MaterialKind::mirror;
    const Environment env = Environment::load(scene);
    const ReferenceRenderer renderer(scene, env);
    for (double x : {0.0, 0.5, 0.97, 0.99999}) {
        const double a = std::asin(x / 4.0);
        const Ray ray{glm::dvec3(0.0, 0.0, 4.0), glm::dvec3(std::sin(a), 0.0, -std::cos(a))};
        const RayTree tree = renderer.trace(ray);
        const ClosedForm cf = closed_form(ray, 1.0, 1.0, 1e9, 0.0, false, 32, 1e-6);  // n -> infinity: F -> 1
        ASSERT_EQ(tree.leaves.size(), 1u);
        EXPECT_EQ(tree.leaves[0].weight(), glm::dvec3(1.0));
        EXPECT_EQ(tree.leaves[0].order, 0);
        EXPECT_NEAR(glm::length(tree.leaves[0].direction - cf.rays.at(0).direction), 0.0, 1e-12);
    }
}

}  // namespace
}  // namespace glassbench
