#include "glassbench/scene/triangle_mesh.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace glassbench {

MeshBounds mesh_bounds(const TriangleMesh& mesh) {
    MeshBounds b{glm::dvec3(std::numeric_limits<double>::infinity()), glm::dvec3(-std::numeric_limits<double>::infinity())};
    for (const glm::dvec3& p : mesh.positions) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
    return b;
}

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

namespace {

// A closed tube: ring i (of `segments`) is the circle of `sides` points centre(i) + r (cos a n(i) +
// sin a b(i)); indices wrap in both directions so the surface has no seam. With (tangent, n, b)
// right-handed, b x tangent = n: the quads' triangles, run along the tube's circle and then along
// the curve, wind counter-clockwise seen from outside.
template <class Frame>
TriangleMesh tube_mesh(int segments, int sides, double r, const Frame& frame) {
    TriangleMesh mesh;
    const double two_pi = 2.0 * glm::pi<double>();
    for (int i = 0; i < segments; ++i) {
        glm::dvec3 centre, n, b;
        frame(two_pi * i / segments, centre, n, b);
        for (int j = 0; j < sides; ++j) {
            const double a = two_pi * j / sides;
            const glm::dvec3 normal = std::cos(a) * n + std::sin(a) * b;
            mesh.positions.push_back(centre + r * normal);
            mesh.normals.push_back(normal);
        }
    }
    const auto id = [&](int i, int j) { return static_cast<unsigned>((i % segments) * sides + j % sides); };
    for (int i = 0; i < segments; ++i)
        for (int j = 0; j < sides; ++j) {
            mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
            mesh.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
        }
    return mesh;
}

}  // namespace

TriangleMesh torus_mesh(double major, double minor, int segments, int sides) {
    // Centre circle (major cos phi, 0, -major sin phi): its tangent (-sin, 0, -cos), n outward
    // (cos, 0, -sin) and b = tangent x n = -Y.
    return tube_mesh(segments, sides, minor, [major](double phi, glm::dvec3& c, glm::dvec3& n, glm::dvec3& b) {
        n = glm::dvec3(std::cos(phi), 0.0, -std::sin(phi));
        c = major * n;
        b = glm::dvec3(0.0, -1.0, 0.0);
    });
}

TriangleMesh trefoil_mesh(double tube, int segments, int sides) {
    return tube_mesh(segments, sides, tube, [](double t, glm::dvec3& c, glm::dvec3& n, glm::dvec3& b) {
        c = glm::dvec3(std::sin(t) + 2.0 * std::sin(2.0 * t), std::cos(t) - 2.0 * std::cos(2.0 * t), -std::sin(3.0 * t)) / 3.0;
        const glm::dvec3 d1(std::cos(t) + 4.0 * std::cos(2.0 * t), -std::sin(t) + 4.0 * std::sin(2.0 * t), -3.0 * std::cos(3.0 * t));
        const glm::dvec3 d2(-std::sin(t) - 8.0 * std::sin(2.0 * t), -std::cos(t) + 8.0 * std::cos(2.0 * t), 9.0 * std::sin(3.0 * t));
        const glm::dvec3 tangent = glm::normalize(d1);
        n = glm::normalize(d2 - glm::dot(d2, tangent) * tangent);  // Frenet normal
        b = glm::cross(tangent, n);
    });
}

std::vector<std::pair<std::string, TriangleMesh>> shipped_meshes() {
    return {{"torus", torus_mesh(0.7, 0.3, 64, 32)}, {"trefoil", trefoil_mesh(0.12, 256, 24)}};
}

std::string obj_text(const TriangleMesh& mesh) {
    std::string s = "# glassbench generated mesh\n";
    char line[128];
    for (const glm::dvec3& p : mesh.positions) {
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
        s += line;
    }
    for (const glm::dvec3& n : mesh.normals) {
        std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", n.x, n.y, n.z);
        s += line;
    }
    for (const auto& t : mesh.triangles) {
        std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", t[0] + 1, t[0] + 1, t[1] + 1, t[1] + 1, t[2] + 1, t[2] + 1);
        s += line;
    }
    return s;
}

}  // namespace glassbench
