#include "glassbench/raytrace/sphere_mesh.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace glassbench {

glm::dvec3 sphere_mesh_normal(double u, double v) {
    const double theta = glm::pi<double>() * v;
    const double phi = 2.0 * glm::pi<double>() * u - glm::pi<double>();
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

SphereMesh make_sphere_mesh(const SphereSettings& sphere) {
    const int segs = sphere.segments, rings = sphere.rings;
    SphereMesh mesh;
    mesh.positions.reserve(static_cast<std::size_t>(segs + 1) * (rings + 1));
    mesh.normals.reserve(mesh.positions.capacity());
    for (int j = 0; j <= rings; ++j)
        for (int i = 0; i <= segs; ++i) {
            const glm::dvec3 n = sphere_mesh_normal(static_cast<double>(i) / segs, static_cast<double>(j) / rings);
            mesh.normals.push_back(n);
            mesh.positions.push_back(sphere.center + sphere.radius * n);
        }
    const auto index = [segs](int i, int j) { return static_cast<unsigned>(j * (segs + 1) + i); };
    mesh.triangles.reserve(static_cast<std::size_t>(2) * segs * (rings - 1));
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < segs; ++i) {
            const unsigned v00 = index(i, j), v10 = index(i + 1, j), v01 = index(i, j + 1), v11 = index(i + 1, j + 1);
            if (j != 0) mesh.triangles.push_back({v00, v10, v01});          // degenerate at the north pole
            if (j != rings - 1) mesh.triangles.push_back({v10, v11, v01});  // degenerate at the south pole
        }
    return mesh;
}

}  // namespace glassbench
