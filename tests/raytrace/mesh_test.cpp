// The mesh geometry mode: the UV-sphere follows the foundation's UV convention and winding, and the
// mesh image converges to the analytic one as the tessellation is refined.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/scene/environment.h"
#include "glassbench/scene/normal_map.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/raytrace/sphere_mesh.h"
#include "test_scenes.h"

namespace glassbench {
namespace {

TEST(SphereMesh, VerticesSitAtTheirUvInTheFoundationsConvention) {
    SphereSettings s;
    s.segments = 12;
    s.rings = 6;
    s.center = glm::dvec3(1.0, 2.0, 3.0);
    s.radius = 2.0;
    const SphereMesh mesh = make_sphere_mesh(s);
    ASSERT_EQ(mesh.positions.size(), 13u * 7u);
    for (int j = 1; j < s.rings; ++j)        // poles have no defined u
        for (int i = 0; i < s.segments; ++i) {  // i = segments repeats the seam at u = 1
            const std::size_t k = static_cast<std::size_t>(j) * (s.segments + 1) + i;
            const SurfaceFrame f = sphere_frame(mesh.normals[k]);
            EXPECT_NEAR(f.u, double(i) / s.segments, 1e-12) << i << "," << j;
            EXPECT_NEAR(f.v, double(j) / s.rings, 1e-12) << i << "," << j;
            EXPECT_NEAR(glm::length(mesh.positions[k] - s.center - s.radius * mesh.normals[k]), 0.0, 1e-12);
        }
}

TEST(SphereMesh, TrianglesAreCounterClockwiseFromOutsideAndNoneDegenerate) {
    SphereSettings s;
    s.segments = 16;
    s.rings = 8;
    const SphereMesh mesh = make_sphere_mesh(s);
    EXPECT_EQ(mesh.triangles.size(), 2u * 16u * 7u);
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
        const glm::dvec3 n = glm::cross(b - a, c - a);
        EXPECT_GT(glm::length(n), 1e-6);
        EXPECT_GT(glm::dot(n, (a + b + c) / 3.0 - s.center), 0.0);
    }
}

double rms_rgb(const Image& a, const Image& b) {
    double sum = 0.0;
    for (std::size_t k = 0; k < a.pixels.size(); k += a.channels.size())
        for (int c = 0; c < 3; ++c) sum += std::pow(double(a.pixels[k + c]) - b.pixels[k + c], 2);
    return std::sqrt(sum / (3.0 * a.width * a.height));
}

TEST(MeshMode, ConvergesToTheAnalyticSphere) {
    Scene scene = test::small_scene(32, 32);
    const Environment env = Environment::load(scene);
    const Image analytic = ReferenceRenderer(scene, env).render().image;
    scene.reference.geometry = GeometryMode::mesh;
    double previous = 1e9;
    for (int segs : {16, 64, 256}) {
        scene.sphere.segments = segs;
        scene.sphere.rings = segs / 2;
        const double e = rms_rgb(ReferenceRenderer(scene, env).render().image, analytic);
        // Faceting error shrinks with the facet size: at least 2x per 4x refinement.
        EXPECT_LT(e, previous / 2.0) << segs;
        previous = e;
    }
    EXPECT_LT(previous, 0.01);  // 256 x 128: the silhouette and normals are within 0.1% of the radius
}

}  // namespace
}  // namespace glassbench
