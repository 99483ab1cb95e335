// The raster and the reference must agree where the raster's method is exact: same camera, same
// environment texels, same pixel centres. These tests render both through the real libraries at
// point sampling (reference spp 1 = pixel centres; raster without MSAA) and bound the difference
// on pixels both renderers see as fully covered by the sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "glassbench/scene/camera.h"
#include "glassbench/scene/environment.h"
#include "glassbench/raster/raster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/scene.h"

using namespace glassbench;

namespace {

Scene base_scene(EnvironmentKind kind) {
    Scene s;
    s.camera.width = 96;
    s.camera.height = 96;
    s.environment.kind = kind;
    s.environment.procedural = ProceduralEnv::direction;
    s.environment.equirect = std::string(GLASSBENCH_SOURCE_DIR) + "/assets/env/courtyard.exr";
    s.environment.face_size = 128;
    s.reference.spp = 1;
    s.reference.environment = EnvironmentLookup::cube;  // the raster's texels: the methods, not the cube, are measured
    s.reference.max_depth = 64;
    s.reference.min_weight = 1e-9;
    s.raster.geometry = GeometryMode::analytic;
    return s;
}

// Per-pixel max-over-channels |raster - reference| on pixels covered in both images, split into the
// interior and the sensitive pixels: the grazing rim (impact parameter above 0.98 radius: incidence
// beyond 78.5 degrees) and, for a bubble, the ring at the critical angle, where the shader's float
// arithmetic diverges fastest from the double reference.
struct Differences {
    std::vector<double> interior;
    std::vector<double> rim;
};

Differences object_differences(const Scene& scene) {
    const Environment env = Environment::load(scene);
    const Image ref = ReferenceRenderer(scene, env).render().image;
    RasterRenderer raster(scene, env);
    const Image approx = raster.render();
    const int rc = ref.channel_index("coverage"), ac = approx.channel_index("coverage");
    const Camera camera(scene.camera);
    Differences diffs;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            if (ref.at(x, y, rc) < 1.0f || approx.at(x, y, ac) < 1.0f) continue;
            const Ray ray = camera.ray(x + 0.5, y + 0.5);
            const double impact = glm::length(glm::cross(ray.direction, scene.sphere().center - ray.origin)) / scene.sphere().radius;
            double d = 0.0;
            for (int c = 0; c < 3; ++c) d = std::max(d, double(std::abs(ref.at(x, y, c) - approx.at(x, y, c))));
            // For a bubble (ior < ior_outside) the first interface turns to total internal
            // reflection at b = ior/ior_outside, where the Fresnel weight has infinite slope.
            const double critical = scene.material().ior / scene.material().ior_outside;
            const bool near_critical = critical < 1.0 && std::abs(impact - critical) < 0.01;
            (impact > 0.98 || near_critical ? diffs.rim : diffs.interior).push_back(d);
        }
    return diffs;
}

double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double d : v) s += d;
    return v.empty() ? 0.0 : s / v.size();
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

}  // namespace

// Colour = direction: a smooth environment in [0, 1], so absolute differences are display units.
TEST(Agreement, AnalyticReflectOnTheMirrorSphereMatchesTheReference) {
    Scene s = base_scene(EnvironmentKind::procedural);
    s.material().kind = MaterialKind::mirror;
    s.raster.method = "reflect";
    const Differences d = object_differences(s);
    ASSERT_GT(d.interior.size(), 2000u);  // the sphere covers ~35% of the 96^2 image
    // Both evaluate reflect() at the same hit point and sample the same cube map; what remains is
    // float vs double arithmetic. The bound: 1/1000 mean on object pixels, rim included.
    std::vector<double> all = d.interior;
    all.insert(all.end(), d.rim.begin(), d.rim.end());
    EXPECT_LT(mean(all), 1e-3);
}

TEST(Agreement, SphereExactWithBouncesMatchesTheReferenceTo1Over255) {
    for (double ior : {1.52, 1.2, 0.8}) {
        Scene s = base_scene(EnvironmentKind::procedural);
        s.material().ior = ior;
        s.raster.method = "sphere-exact";
        s.raster.bounces = 8;
        const Differences d = object_differences(s);
        ASSERT_GT(d.interior.size(), 2000u);
        // 8 bounces leave < 1e-4 of the energy in the tail for these indices, so 99.9% of the
        // interior is within one 8-bit step (measured: 99.9th percentile 0.0038 at 1.52 with the
        // rim excluded; mean 2.5e-4 with it). On the sensitive pixels float refraction in the
        // shader diverges from the double reference: measured up to 0.031, bounded here at 0.05.
        EXPECT_LT(quantile(d.interior, 0.999), 1.0 / 255.0) << "ior " << ior;
        EXPECT_LT(quantile(d.rim, 1.0), 0.05) << "ior " << ior;
    }
}

// The HDR courtyard (values up to ~18 near the sun) with dispersion: each channel follows its own
// path in both renderers.
TEST(Agreement, SphereExactWithDispersionMatchesTheReferenceOnTheCourtyard) {
    Scene s = base_scene(EnvironmentKind::equirect);
    s.material().dispersion = glm::dvec3(1.51, 1.52, 1.53);
    s.raster.method = "sphere-exact";
    s.raster.bounces = 8;
    const Differences d = object_differences(s);
    ASSERT_GT(d.interior.size(), 2000u);
    EXPECT_LT(quantile(d.interior, 0.99), 1.0 / 255.0);
}

// The seed's single refraction keeps an honest, large error: if it ever matched the reference,
// the method would have silently changed.
TEST(Agreement, SeedRefractionIsFarFromTheReference) {
    Scene s = base_scene(EnvironmentKind::procedural);
    s.raster.method = "refract";
    EXPECT_GT(mean(object_differences(s).interior), 0.05);
}
