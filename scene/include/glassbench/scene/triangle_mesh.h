// Triangle meshes in the scene's world units, and the one UV-sphere generator every renderer draws
// (the reference's mesh geometry mode, the raster, the live page through the data it is given).
// Depends on GLM and scene.h.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "glassbench/scene/scene.h"

namespace glassbench {

struct TriangleMesh {
    std::vector<glm::dvec3> positions;               // world units
    std::vector<glm::dvec3> normals;                 // unit shading normal per vertex, outward
    std::vector<std::array<unsigned, 3>> triangles;  // vertex indices, counter-clockwise seen from outside
};

// The unit normal at u, v of the sphere's UV convention (normal_map.h, the inverse of sphere_frame):
// theta = pi v, phi = 2 pi (u - 0.5), n = (sin theta cos phi, cos theta, sin theta sin phi).
glm::dvec3 uv_sphere_normal(double u, double v);

// Vertex (i, j), i in [0, segments], j in [0, rings], at center + radius * uv_sphere_normal(i/segments,
// j/rings), index j (segments + 1) + i (the seam and the poles are duplicated, as UV texturing
// needs). Each quad (i, j)-(i+1, j+1) becomes (v00, v10, v01) and (v10, v11, v01), dropping the
// triangle that degenerates at a pole: 2 segments (rings - 1) triangles.
TriangleMesh uv_sphere_mesh(const SphereSettings& sphere);

}  // namespace glassbench
