// Secondary rays at every angle, tangent and grazing included: no self-intersection, no missed exit
// hit, and no NaN or Inf anywhere in the image over a sweep of indices and grazing views.
#include <cmath>
#include <limits>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/scene/environment.h"
#include "glassbench/core/error.h"
#include "glassbench/core/image.h"
#include "glassbench/raytrace/ray_caster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/triangle_mesh.h"
#include "test_scenes.h"

namespace glassbench {
namespace {

glm::dvec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
}

// A unit direction at angle asin(|cos_n|) to the tangent plane of normal n: cos_n < 0 points inwards.
glm::dvec3 direction_with_normal_cosine(const glm::dvec3& n, double cos_n, std::mt19937_64& rng) {
    const glm::dvec3 t = glm::normalize(glm::cross(n, random_unit(rng)));
    return glm::normalize(cos_n * n + std::sqrt(1.0 - cos_n * cos_n) * t);
}

// Cosines with the normal from head-on to 1e-12 off tangent.
const double kCosines[] = {1.0, 0.5, 0.1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12};

TEST(RobustRays, AnalyticSphereNeverSelfHitsNorMissesTheExit) {
    SphereSettings sphere;
    sphere.center = glm::dvec3(0.3, -0.2, 0.1);
    sphere.radius = 1.7;
    const RayCaster caster(sphere, GeometryMode::analytic);
    std::mt19937_64 rng(7);
    int missed = 0, self_hits = 0, escaped_hits = 0, rays = 0;
    for (int k = 0; k < 2000; ++k) {
        const glm::dvec3 n = random_unit(rng);
        const glm::dvec3 p = sphere.center + sphere.radius * n;
        for (double c : kCosines) {
            const glm::dvec3 in = direction_with_normal_cosine(n, -c, rng);
            const double chord = -2.0 * glm::dot(p - sphere.center, in);
            const auto h = caster.cast(CastRay{p, in, 0});
            ++rays;
            if (!h) { ++missed; continue; }
            // A self-hit would return t ~ 0 where the chord is long; 1e-9 relative is far above rounding.
            if (std::abs(h->t - chord) > 1e-9 * sphere.radius) ++self_hits;
            EXPECT_NEAR(glm::length(h->position - sphere.center), sphere.radius, 1e-12);
            const auto out = caster.cast(CastRay{p, direction_with_normal_cosine(n, c, rng), 0});
            if (out) ++escaped_hits;
        }
    }
    RecordProperty("rays", rays);
    EXPECT_EQ(missed, 0);
    EXPECT_EQ(self_hits, 0);
    EXPECT_EQ(escaped_hits, 0);
}

TEST(RobustRays, RaysFromStrictlyInsideFindTheSurface) {
    SphereSettings sphere;
    const RayCaster caster(sphere, GeometryMode::analytic);
    std::mt19937_64 rng(11);
    for (int k = 0; k < 2000; ++k) {
        const glm::dvec3 o = random_unit(rng) * std::uniform_real_distribution<double>(0.0, 0.999999)(rng);
        const auto h = caster.cast(CastRay{o, random_unit(rng), -1});
        ASSERT_TRUE(h.has_value());
        EXPECT_NEAR(glm::length(h->position), 1.0, 1e-12);
    }
}

// Nearest hit over every triangle by brute force in double precision (excluding `skip`).
double brute_force_hit(const TriangleMesh& mesh, const glm::dvec3& o, const glm::dvec3& d, int skip) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
        if (static_cast<int>(k) == skip) continue;
        const glm::dvec3 p0(glm::vec3(mesh.positions[mesh.triangles[k][0]]));
        const glm::dvec3 e1 = glm::dvec3(glm::vec3(mesh.positions[mesh.triangles[k][1]])) - p0;
        const glm::dvec3 e2 = glm::dvec3(glm::vec3(mesh.positions[mesh.triangles[k][2]])) - p0;
        const glm::dvec3 pv = glm::cross(d, e2), tv = o - p0, qv = glm::cross(tv, e1);
        const double det = glm::dot(e1, pv);
        if (std::abs(det) < 1e-300) continue;
        const double u = glm::dot(tv, pv) / det, v = glm::dot(d, qv) / det, t = glm::dot(e2, qv) / det;
        if (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0) best = std::min(best, t);
    }
    return best;
}

TEST(RobustRays, MeshNeverSelfHitsNorMissesTheExit) {
    // Mesh mode traverses float triangles: down to 1e-6 off the facet plane every inward ray finds
    // the right exit and no outward ray hits. Closer to the plane float rounding decides the side
    // (about half of the rays at 1e-8; docs/reference.md), which the analytic sphere does not have.
    const double cosines[] = {1.0, 0.5, 0.1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
    SphereSettings sphere;
    sphere.segments = 32;
    sphere.rings = 16;
    const TriangleMesh mesh = uv_sphere_mesh(sphere);
    const RayCaster caster(sphere, GeometryMode::mesh);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    int missed = 0, wrong = 0, escaped_hits = 0;
    for (int k = 0; k < 300; ++k) {
        const int tri = static_cast<int>(uni(rng) * mesh.triangles.size());
        const auto& t = mesh.triangles[tri];
        // Points anywhere on the triangle, a third of them within 1e-7 of an edge.
        double a = uni(rng), b = uni(rng) * (1.0 - a);
        const bool near_edge = k % 3 == 0;
        if (near_edge) b = 1.0 - a - 1e-7;
        const glm::dvec3 p0(glm::vec3(mesh.positions[t[0]])), p1(glm::vec3(mesh.positions[t[1]])),
            p2(glm::vec3(mesh.positions[t[2]]));
        const glm::dvec3 o = (1.0 - a - b) * p0 + a * p1 + b * p2;
        const glm::dvec3 ng = glm::normalize(glm::cross(p1 - p0, p2 - p0));
        for (double c : cosines) {
            const glm::dvec3 in = direction_with_normal_cosine(ng, -c, rng);
            const glm::dvec3 expected = o + brute_force_hit(mesh, o, in, tri) * in;
            const auto h = caster.cast(CastRay{o, in, tri});
            if (!h) { ++missed; continue; }
            // Away from edges and from the facet plane (cos >= 1e-2): a self-hit lands at the origin,
            // a wrong facet a facet away (~0.1); the origin offset and float traversal move the
            // right hit by well under 1e-3. Near an edge, or closer to the plane, a grazing ray's
            // first hit is a neighbour facet a few ulps past the edge, where the 1e-6 origin offset
            // decides which one (and the double brute force loses rays through edges), so only the
            // existence of a hit is checked there.
            if (!near_edge && c >= 1e-2 && std::isfinite(expected.x) && glm::length(h->position - expected) > 1e-3) ++wrong;
            if (caster.cast(CastRay{o, direction_with_normal_cosine(ng, c, rng), tri})) ++escaped_hits;
        }
    }
    EXPECT_EQ(missed, 0);
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(escaped_hits, 0);
}

TEST(RobustRays, ImpossibleSettingsAreInputErrors) {
    SphereSettings flat;
    flat.radius = 0.0;
    EXPECT_THROW(RayCaster(flat, GeometryMode::analytic), InputError);
    Scene scene = test::small_scene(4, 4);
    const Environment env = Environment::load(scene);
    scene.reference.spp = 0;
    EXPECT_THROW(ReferenceRenderer(scene, env), InputError);
    scene = test::small_scene(4, 4);
    scene.material().ior_outside = -1.0;
    EXPECT_THROW(ReferenceRenderer(scene, env), InputError);
    scene = test::small_scene(4, 4);
    scene.material().dispersion = glm::dvec3(1.5, 0.0, 1.5);
    EXPECT_THROW(ReferenceRenderer(scene, env), InputError);
}

// Eye 2e-4 above the surface (twice the nearest validate.h allows), looking along it: nearly every
// hit is grazing.
Scene grazing_view(double ior) {
    Scene s = test::small_scene(16, 16);
    s.material().ior = ior;
    s.camera.eye = glm::dvec3(0.0, 0.0, 1.0002);
    s.camera.target = glm::dvec3(0.0, -1.0, 1.0002);
    s.camera.up = glm::dvec3(0.0, 0.0, 1.0);
    s.camera.fov_y = 120.0;
    return s;
}

TEST(RobustRays, NoNaNOrInfOverIorSweepAndGrazingViews) {
    const Environment env = Environment::load(test::small_scene());
    const auto nonfinite_in_render = [&](const Scene& scene) {
        return count_nonfinite(ReferenceRenderer(scene, env).render().image);
    };
    for (double ior = 0.5; ior <= 3.0 + 1e-9; ior += 0.25) {
        Scene far = test::small_scene(16, 16);
        far.material().ior = ior;
        ASSERT_EQ(nonfinite_in_render(far), 0u) << "ior " << ior;
        Scene grazing = grazing_view(ior);
        grazing.material().absorption = glm::dvec3(0.1);
        ASSERT_EQ(nonfinite_in_render(grazing), 0u) << "grazing, ior " << ior;
    }
    Scene opaque = test::small_scene(16, 16);  // absorption underflows every internal path to 0
    opaque.material().absorption = glm::dvec3(1e6);
    opaque.reference.mode = TransportMode::path;
    ASSERT_EQ(nonfinite_in_render(opaque), 0u) << "opaque, path mode";
    const NormalMap noise = NormalMap::builtin("noise");
    for (double ior : {0.5, 1.0, 1.5, 3.0}) {
        Scene grazing = grazing_view(ior);
        grazing.material().normal_map.builtin = "noise";
        grazing.material().normal_map.strength = 16.0;
        ASSERT_EQ(count_nonfinite(ReferenceRenderer(grazing, RenderAssets(env, &noise)).render().image), 0u)
            << "grazing with a strong normal map, ior " << ior;
    }
}

}  // namespace
}  // namespace glassbench
