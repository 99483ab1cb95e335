// Rays leaving the analytic sphere are resolved in closed form without Embree (RayCaster::cast):
// over random, grazing and tangent rays, inward and outward, on centred and off-centre spheres,
// the result is bitwise what the forced Embree traversal of the same rays returns.
#include <cmath>
#include <cstring>
#include <optional>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/raytrace/ray_caster.h"
#include "ray_caster_access.h"

namespace glassbench {
namespace {

glm::dvec3 random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> g;
    return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
}

// Leaving rays from points c + r n (as every hit of the transport is), in random directions and at
// cosines with the normal from head-on to exactly tangent, both ways; plus camera rays in between,
// so that the runs of traversed rays are exercised too.
std::vector<CastRay> leaving_rays(const SphereSettings& s, std::mt19937_64& rng) {
    const double cosines[] = {1.0, 0.5, 0.1, 1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 1e-300, 0.0};
    std::vector<CastRay> rays;
    for (int k = 0; k < 3000; ++k) {
        const glm::dvec3 n = random_unit(rng);
        const glm::dvec3 p = s.center + s.radius * n;
        rays.push_back(CastRay{p, random_unit(rng), 0});
        const glm::dvec3 t = glm::normalize(glm::cross(n, random_unit(rng)));
        for (double c : cosines)
            for (double sign : {-1.0, 1.0})
                rays.push_back(CastRay{p, glm::normalize(sign * c * n + std::sqrt(1.0 - c * c) * t), 0});
        if (k % 7 == 0) rays.push_back(CastRay{s.center + 4.0 * s.radius * n, -random_unit(rng), -1});
    }
    return rays;
}

bool same_bits(const glm::dvec3& a, const glm::dvec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_bits(const std::optional<SurfaceHit>& a, const std::optional<SurfaceHit>& b) {
    if (a.has_value() != b.has_value()) return false;
    if (!a) return true;
    return std::memcmp(&a->t, &b->t, sizeof a->t) == 0 && same_bits(a->position, b->position) &&
           same_bits(a->geometric_normal, b->geometric_normal) && same_bits(a->shading_normal, b->shading_normal) &&
           a->primitive == b->primitive;
}

void expect_bypass_matches_embree(const SphereSettings& sphere, unsigned seed) {
    const RayCaster caster(sphere, GeometryMode::analytic);
    std::mt19937_64 rng(seed);
    const std::vector<CastRay> rays = leaving_rays(sphere, rng);
    std::vector<std::optional<SurfaceHit>> bypassed(rays.size()), traversed(rays.size());
    caster.cast(rays.data(), rays.size(), bypassed.data());
    detail::RayCasterAccess::cast_through_embree(caster, rays.data(), rays.size(), traversed.data());
    int differ = 0, hits = 0;
    for (std::size_t k = 0; k < rays.size(); ++k) {
        if (!same_bits(bypassed[k], traversed[k])) ++differ;
        if (bypassed[k]) ++hits;
    }
    testing::Test::RecordProperty("rays", static_cast<int>(rays.size()));
    EXPECT_EQ(differ, 0);
    // Guards the test itself: about half the rays head inwards and must hit.
    EXPECT_GT(hits, static_cast<int>(rays.size()) / 3);
}

TEST(ClosedFormBypass, UnitSphereAtOriginGivesEmbreesBits) { expect_bypass_matches_embree(SphereSettings{}, 3); }

TEST(ClosedFormBypass, OffCentreSphereGivesEmbreesBits) {
    SphereSettings sphere;
    sphere.center = glm::dvec3(0.3, -0.2, 0.1);
    sphere.radius = 1.7;
    expect_bypass_matches_embree(sphere, 5);
}

// Six radii off the origin: the float rounding of the origin is then six times larger relative to
// the box padding than at the origin.
TEST(ClosedFormBypass, DistantSmallSphereGivesEmbreesBits) {
    SphereSettings sphere;
    sphere.center = glm::dvec3(2.5, -1.5, 1.2);
    sphere.radius = 0.5;
    expect_bypass_matches_embree(sphere, 9);
}

// RayCaster::cast over columns (what the transport calls) against the ray-by-ray cast, on the same
// mixed rays: every hit and miss the same, bit for bit, in both geometry modes. In mesh mode the
// leaving rays name triangle 0, so most are traversed with the leaving-triangle filter.
void expect_columns_match_rays(GeometryMode mode, unsigned seed) {
    SphereSettings sphere;
    sphere.center = glm::dvec3(0.3, -0.2, 0.1);
    const RayCaster caster(sphere, mode);
    std::mt19937_64 rng(seed);
    std::vector<CastRay> rays = leaving_rays(sphere, rng);
    // Ends on rays aimed at the centre, which hit: the last, partial packet is compared on hits too.
    for (int k = 0; k < 7; ++k) {
        const glm::dvec3 u = random_unit(rng);
        rays.push_back(CastRay{sphere.center + 5.0 * sphere.radius * u, -u, -1});
    }
    const std::size_t n = rays.size();
    std::vector<double> ox(n), oy(n), oz(n), dx(n), dy(n), dz(n), t(n), px(n), py(n), pz(n), gx(n), gy(n), gz(n), sx(n), sy(n), sz(n);
    std::vector<int> leaving(n), primitive(n), object(n);
    std::vector<char> hit(n);
    for (std::size_t k = 0; k < n; ++k) {
        ox[k] = rays[k].origin.x, oy[k] = rays[k].origin.y, oz[k] = rays[k].origin.z;
        dx[k] = rays[k].direction.x, dy[k] = rays[k].direction.y, dz[k] = rays[k].direction.z;
        leaving[k] = rays[k].leaving;
    }
    caster.cast(RayColumns{ox.data(), oy.data(), oz.data(), dx.data(), dy.data(), dz.data(), leaving.data()}, n,
                HitColumns{hit.data(), t.data(), px.data(), py.data(), pz.data(), gx.data(), gy.data(), gz.data(), sx.data(),
                           sy.data(), sz.data(), primitive.data(), object.data()});
    std::vector<std::optional<SurfaceHit>> expected(n);
    caster.cast(rays.data(), n, expected.data());
    int differ = 0, hits = 0;
    for (std::size_t k = 0; k < n; ++k) {
        std::optional<SurfaceHit> got;
        if (hit[k]) got = SurfaceHit(t[k], glm::dvec3(px[k], py[k], pz[k]), glm::dvec3(gx[k], gy[k], gz[k]),
                                     glm::dvec3(sx[k], sy[k], sz[k]), primitive[k]);
        if (!same_bits(got, expected[k])) ++differ;
        if (got) ++hits;
    }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(hits, static_cast<int>(n) / 10);  // guards the test: hits are compared, not only misses
}

TEST(ColumnCast, AnalyticGivesTheBitsOfTheRayByRayCast) { expect_columns_match_rays(GeometryMode::analytic, 11); }

TEST(ColumnCast, MeshGivesTheBitsOfTheRayByRayCast) { expect_columns_match_rays(GeometryMode::mesh, 13); }

}  // namespace
}  // namespace glassbench
