// The one UV-sphere generator: its vertices follow the sphere's UV convention (normal_map.h, checked
// through sphere_frame, its inverse) and its triangles wind counter-clockwise seen from outside.
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "glassbench/scene/normal_map.h"
#include "glassbench/scene/triangle_mesh.h"

namespace glassbench {
namespace {

TEST(UvSphereMesh, VerticesSitAtTheirUvInTheFoundationsConvention) {
    SphereSettings s;
    s.segments = 12;
    s.rings = 6;
    s.center = glm::dvec3(1.0, 2.0, 3.0);
    s.radius = 2.0;
    const TriangleMesh mesh = uv_sphere_mesh(s);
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

TEST(UvSphereMesh, TrianglesAreCounterClockwiseFromOutsideAndNoneDegenerate) {
    SphereSettings s;
    s.segments = 16;
    s.rings = 8;
    const TriangleMesh mesh = uv_sphere_mesh(s);
    EXPECT_EQ(mesh.triangles.size(), 2u * 16u * 7u);
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
        const glm::dvec3 n = glm::cross(b - a, c - a);
        EXPECT_GT(glm::length(n), 1e-6);
        EXPECT_GT(glm::dot(n, (a + b + c) / 3.0 - s.center), 0.0);
    }
}

TEST(UvSphereMesh, NormalsAreUnitAndOutward) {
    SphereSettings s;
    s.segments = 9;
    s.rings = 5;
    s.center = glm::dvec3(-1.0, 0.5, 2.0);
    const TriangleMesh mesh = uv_sphere_mesh(s);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (std::size_t k = 0; k < mesh.normals.size(); ++k) {
        EXPECT_NEAR(glm::length(mesh.normals[k]), 1.0, 1e-15);  // sin^2 + cos^2 in double
        EXPECT_GT(glm::dot(mesh.normals[k], mesh.positions[k] - s.center), 0.0);
    }
}

}  // namespace
}  // namespace glassbench
