#include "glassbench/scene/triangle_mesh.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace glassbench {

glm::dvec3 uv_sphere_normal(double u, double v) {
    const double pi = glm::pi<double>();
    const double phi = 2.0 * pi * (u - 0.5), theta = pi * v;
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

TriangleMesh uv_sphere_mesh(const SphereSettings& s) {
    TriangleMesh mesh;
    const std::size_t vertices = static_cast<std::size_t>(s.segments + 1) * (s.rings + 1);
    mesh.positions.reserve(vertices);
    mesh.normals.reserve(vertices);
    for (int j = 0; j <= s.rings; ++j)
        for (int i = 0; i <= s.segments; ++i) {
            const glm::dvec3 n = uv_sphere_normal(static_cast<double>(i) / s.segments, static_cast<double>(j) / s.rings);
            mesh.normals.push_back(n);
            mesh.positions.push_back(s.center + s.radius * n);
        }
    const auto id = [&s](int i, int j) { return static_cast<unsigned>(j * (s.segments + 1) + i); };
    mesh.triangles.reserve(static_cast<std::size_t>(2) * s.segments * (s.rings - 1));
    for (int j = 0; j < s.rings; ++j)
        for (int i = 0; i < s.segments; ++i) {
            // (i, j) -> (i+1, j) runs along +u (east), (i, j) -> (i, j+1) along +v (south): this
            // order winds counter-clockwise seen from outside.
            if (j > 0) mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
            if (j < s.rings - 1) mesh.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return mesh;
}

}  // namespace glassbench
