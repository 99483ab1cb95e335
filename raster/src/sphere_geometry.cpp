#include "sphere_geometry.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace glassbench::raster_detail {

namespace {

void push_vertex(TriangleMesh& mesh, const glm::dvec3& position, const glm::dvec3& normal) {
    for (int k = 0; k < 3; ++k) mesh.vertices.push_back(static_cast<float>(position[k]));
    for (int k = 0; k < 3; ++k) mesh.vertices.push_back(static_cast<float>(normal[k]));
}

}  // namespace

TriangleMesh uv_sphere_mesh(const SphereSettings& s) {
    const double pi = glm::pi<double>();
    TriangleMesh mesh;
    for (int j = 0; j <= s.rings; ++j)
        for (int i = 0; i <= s.segments; ++i) {
            const double u = static_cast<double>(i) / s.segments, v = static_cast<double>(j) / s.rings;
            const double phi = 2.0 * pi * (u - 0.5), theta = pi * v;
            const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            push_vertex(mesh, s.center + s.radius * n, n);
        }
    const auto id = [&](int i, int j) { return static_cast<unsigned>(j * (s.segments + 1) + i); };
    for (int j = 0; j < s.rings; ++j)
        for (int i = 0; i < s.segments; ++i) {
            // (i, j) -> (i+1, j) runs along +u (east), (i, j) -> (i, j+1) along +v (south): this
            // order winds counter-clockwise seen from outside.
            if (j > 0) mesh.indices.insert(mesh.indices.end(), {id(i, j), id(i + 1, j), id(i, j + 1)});
            if (j < s.rings - 1) mesh.indices.insert(mesh.indices.end(), {id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return mesh;
}

std::vector<float> corner_vertices(const TriangleMesh& mesh) {
    std::vector<float> out;
    out.reserve(mesh.indices.size() * kCornerVertexFloats);
    const auto position = [&](unsigned v) { return &mesh.vertices[6 * static_cast<std::size_t>(v)]; };
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            out.insert(out.end(), position(mesh.indices[t + k]), position(mesh.indices[t + k]) + 3);
            for (int c = 0; c < 3; ++c) out.insert(out.end(), position(mesh.indices[t + c]), position(mesh.indices[t + c]) + 3);
            for (int c = 0; c < 3; ++c) out.insert(out.end(), position(mesh.indices[t + c]) + 3, position(mesh.indices[t + c]) + 6);
        }
    return out;
}

TriangleMesh silhouette_proxy(const SphereSettings& s, const glm::dvec3& eye) {
    const glm::dvec3 axis = s.center - eye;
    const double d = glm::length(axis);
    const glm::dvec3 w = axis / d;
    const glm::dvec3 helper = std::abs(w.y) < 0.9 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 a = glm::normalize(glm::cross(w, helper));
    const glm::dvec3 b = glm::cross(a, w);
    const double along = d - s.radius;
    const double half = 1.01 * along * s.radius / std::sqrt(d * d - s.radius * s.radius);
    const glm::dvec3 c = eye + along * w;
    TriangleMesh mesh;
    push_vertex(mesh, c - half * a - half * b, -w);
    push_vertex(mesh, c + half * a - half * b, -w);
    push_vertex(mesh, c + half * a + half * b, -w);
    push_vertex(mesh, c - half * a + half * b, -w);
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

DepthRange depth_range(const SphereSettings& s, const glm::dvec3& eye) {
    const double d = glm::length(s.center - eye);
    return {0.5 * (d - s.radius), 2.0 * (d + s.radius)};
}

}  // namespace glassbench::raster_detail
