// The UV-sphere triangle mesh the raster draws, for the reference's mesh geometry mode (so that
// tessellation error can be told apart from method error). The vertex formula is the contract both
// renderers follow (docs/reference.md, "Mesh geometry"). Depends on GLM, scene.h.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "glassbench/scene/scene.h"

namespace glassbench {

struct SphereMesh {
    std::vector<glm::dvec3> positions;               // (segments+1)*(rings+1) vertices, index j*(segments+1)+i
    std::vector<glm::dvec3> normals;                 // unit outward sphere normal at each vertex
    std::vector<std::array<unsigned, 3>> triangles;  // counter-clockwise seen from outside, 2*segments*(rings-1)
};

// The unit normal of the vertex at u = i/segments, v = j/rings, inverting the foundation's UV
// convention (normal_map.h): theta = pi v, phi = 2 pi u - pi, n = (sin theta cos phi, cos theta, sin theta sin phi).
glm::dvec3 sphere_mesh_normal(double u, double v);

// Vertices center + radius * sphere_mesh_normal(i/segments, j/rings) for i in [0, segments],
// j in [0, rings] (the seam and the poles are duplicated, as UV texturing needs); each quad
// (i, j)-(i+1, j+1) becomes (v00, v10, v01) and (v10, v11, v01), dropping the triangle that
// degenerates at a pole.
SphereMesh make_sphere_mesh(const SphereSettings& sphere);

}  // namespace glassbench
