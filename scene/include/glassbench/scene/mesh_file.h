// The scene's mesh objects: OBJ, PLY and glTF 2.0 files read through assimp, checked closed and
// manifold (a refractive solid needs an inside), wound outward, placed in the world by the object's
// transform; and the checks that need the loaded geometry (overlaps, the eye and the environment).
// Depends on triangle_mesh.h (assimp stays in mesh_file.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glassbench/scene/scene.h"
#include "glassbench/scene/triangle_mesh.h"
#include "glassbench/scene/validate.h"

namespace glassbench {

inline constexpr std::size_t kMaxMeshTriangles = std::size_t{1} << 22;    // 4,194,304 triangles per mesh
inline constexpr std::uint64_t kMaxMeshFileBytes = std::uint64_t{1} << 30;  // 1 GiB per mesh file

// The triangles of every mesh in the file, in the file's own units (glTF node transforms applied),
// with the file's vertex normals if every vertex has one (else `normals` is empty). Throws InputError
// "<path>: <problem>" for a file that is missing, not regular, too large, unreadable by assimp,
// without triangles, with more than kMaxMeshTriangles or with a NaN/Inf coordinate.
TriangleMesh read_mesh_file(const std::string& path);

// What makes a mesh a solid: every edge (vertices joined by position) shared by exactly two
// triangles that run it in opposite directions, and no triangle of zero area. Throws InputError
// "<where>: <count> <defect> ..." naming the first kind found (open edges, non-manifold edges,
// inconsistently wound edges, degenerate triangles), or a mesh enclosing no volume.
void check_closed_mesh(const TriangleMesh& mesh, const std::string& where);

// The signed volume the triangles enclose (divergence theorem): > 0 when they wind outward.
double enclosed_volume(const TriangleMesh& mesh);

// The file's mesh in the world: scaled, rotated, translated (MeshTransform), wound outward, with
// shading normals: smooth ones from the file (transformed by the inverse transpose) or, without
// them, the angle-weighted average of the faces around each position (Thürmer & Wüthrich 1998);
// flat ones, each triangle with its own three vertices and its plane's normal.
TriangleMesh place_mesh(const TriangleMesh& file_mesh, const MeshSettings& settings);

// Object i of the scene (a mesh) read, checked and placed; messages name the file.
TriangleMesh load_object_mesh(const Scene& scene, std::size_t i);

// The rules between objects that need their geometry, after validate_scene: no mesh may reach into
// a sphere (closest point farther than the radius, the centre outside the mesh); two meshes' bounding
// boxes must be disjoint (a conservative test: interlocking or nested meshes are refused); the eye
// lies outside every mesh; a finite environment's sphere holds every vertex. `meshes[i]` is object
// i's placed mesh (empty for a sphere). Throws InputError naming the objects.
void check_scene_geometry(const Scene& scene, const std::vector<TriangleMesh>& meshes);

// The distance from `point` to the nearest point of the mesh's triangles, in double over every
// triangle (Ericson's closest point on a triangle).
double distance_to_mesh(const TriangleMesh& mesh, const glm::dvec3& point);

// Every object's bounds seen from `eye` (validate.h's ObjectBounds): a sphere's from its centre
// and radius, a mesh's from meshes[i] (its box, its farthest vertex and distance_to_mesh); a mesh
// is unknown when `meshes` is null. What the precision rules check and the raster's depth planes
// (depth_planes) are made of.
std::vector<ObjectBounds> object_bounds(const Scene& scene, const std::vector<TriangleMesh>* meshes, const glm::dvec3& eye);

// The parity of the triangles a ray from `point` crosses: true when the point lies inside the
// closed mesh.
bool inside_mesh(const TriangleMesh& mesh, const glm::dvec3& point);

}  // namespace glassbench
