#include "sphere_geometry.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "glassbench/core/error.h"
#include "glassbench/scene/mesh_file.h"

namespace glassbench::raster_detail {

namespace {

void push_vertex(GpuMesh& mesh, const glm::dvec3& position, const glm::dvec3& normal) {
    for (int k = 0; k < 3; ++k) mesh.vertices.push_back(static_cast<float>(position[k]));
    for (int k = 0; k < 3; ++k) mesh.vertices.push_back(static_cast<float>(normal[k]));
}

}  // namespace

GpuMesh gpu_mesh(const TriangleMesh& in) {
    GpuMesh mesh;
    mesh.vertices.reserve(6 * in.positions.size());
    for (std::size_t k = 0; k < in.positions.size(); ++k) push_vertex(mesh, in.positions[k], in.normals[k]);
    mesh.indices.reserve(3 * in.triangles.size());
    for (const auto& t : in.triangles) mesh.indices.insert(mesh.indices.end(), t.begin(), t.end());
    return mesh;
}

namespace {

// Appends a CornerMesh vertex at mesh point `point` carrying the corners of `triangle` (its three
// indices into mesh), or zeros where no triangle reads them; returns its index.
unsigned push_corner_vertex(CornerMesh& out, const GpuMesh& mesh, unsigned point, const unsigned* triangle) {
    const auto vertex = [&](unsigned v) { return mesh.vertices.begin() + 6 * static_cast<std::ptrdiff_t>(v); };
    const auto index = static_cast<unsigned>(out.vertices.size() / static_cast<std::size_t>(out.floats));
    out.vertices.insert(out.vertices.end(), vertex(point), vertex(point) + 3);
    if (!triangle) {
        out.vertices.resize(out.vertices.size() + static_cast<std::size_t>(out.floats) - 3, 0.0f);
        return index;
    }
    for (int c = 0; c < 3; ++c) out.vertices.insert(out.vertices.end(), vertex(triangle[c]), vertex(triangle[c]) + 3);
    for (int c = 0; c < 3; ++c) out.vertices.insert(out.vertices.end(), vertex(triangle[c]) + 3, vertex(triangle[c]) + 6);
    if (!mesh.thickness.empty())
        for (int c = 0; c < 3; ++c) out.vertices.push_back(mesh.thickness[triangle[c]]);
    return index;
}

}  // namespace

CornerMesh corner_mesh(const GpuMesh& mesh) {
    constexpr unsigned kNone = ~0u;
    CornerMesh out;
    out.floats = mesh.thickness.empty() ? kCornerVertexFloats : kCornerThicknessFloats;
    out.indices.reserve(mesh.indices.size());
    std::vector<unsigned> latest(mesh.vertices.size() / 6, kNone);  // the newest vertex of `out` at each mesh point
    const auto age = [&](unsigned point) {
        const auto count = static_cast<unsigned>(out.vertices.size() / static_cast<std::size_t>(out.floats));
        return latest[point] == kNone ? kNone : count - latest[point];
    };
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const unsigned* triangle = &mesh.indices[t];
        // The triangle's own vertex goes at the corner copied longest ago, so that it is also the
        // copy the next triangles at that point index; the corners are rotated to put it last,
        // which keeps their winding.
        int own = 2;
        for (int c = 0; c < 2; ++c)
            if (age(triangle[c]) > age(triangle[own])) own = c;
        for (int k = 1; k <= 2; ++k) {
            const unsigned point = triangle[(own + k) % 3];
            if (age(point) >= kCornerReuse) latest[point] = push_corner_vertex(out, mesh, point, nullptr);
            out.indices.push_back(latest[point]);
        }
        latest[triangle[own]] = push_corner_vertex(out, mesh, triangle[own], triangle);
        out.indices.push_back(latest[triangle[own]]);
    }
    return out;
}

GpuMesh silhouette_proxy(const SphereSettings& s, const glm::dvec3& eye) {
    const glm::dvec3 axis = s.center - eye;
    const double d = glm::length(axis);
    const glm::dvec3 w = axis / d;
    const glm::dvec3 helper = std::abs(w.y) < 0.9 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 a = glm::normalize(glm::cross(w, helper));
    const glm::dvec3 b = glm::cross(a, w);
    const double along = d - s.radius;
    const double half = 1.01 * along * s.radius / std::sqrt(d * d - s.radius * s.radius);
    const glm::dvec3 c = eye + along * w;
    GpuMesh mesh;
    push_vertex(mesh, c - half * a - half * b, -w);
    push_vertex(mesh, c + half * a - half * b, -w);
    push_vertex(mesh, c + half * a + half * b, -w);
    push_vertex(mesh, c - half * a + half * b, -w);
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

std::vector<SphereSettings> bounding_spheres(const Scene& scene, const std::vector<TriangleMesh>* meshes) {
    std::vector<SphereSettings> bounds;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectSettings& o = scene.objects[i];
        if (o.shape == ShapeKind::sphere) {
            bounds.push_back(o.sphere);
            continue;
        }
        if (!meshes || meshes->size() <= i) throw Error(fmt::format("raster: objects[{}] is a mesh and no triangles were given for it", i));
        const MeshBounds box = mesh_bounds((*meshes)[i]);
        SphereSettings b;
        b.center = box.centre();
        b.radius = glm::length(box.half_extent());
        bounds.push_back(b);
    }
    return bounds;
}

std::vector<ObjectBounds> bounds_seen_from(const Scene& scene, const std::vector<TriangleMesh>* meshes, const glm::dvec3& eye) {
    std::vector<ObjectBounds> bounds = object_bounds(scene, meshes, eye);
    for (std::size_t i = 0; i < bounds.size(); ++i)
        if (!bounds[i].known) throw Error(fmt::format("raster: objects[{}] is a mesh and no triangles were given for it", i));
    return bounds;
}

}  // namespace glassbench::raster_detail
