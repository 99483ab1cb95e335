// The geometry the raster draws: the scene's UV-sphere mesh (triangle_mesh.h) as float vertices,
// the bounding proxy of the analytic silhouette, and the objects' bounds the depth planes are made of.
// Private to the raster library. Depends on the scene library and GLM.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "glassbench/raster/raster.h"
#include "glassbench/scene/camera.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/triangle_mesh.h"
#include "glassbench/scene/validate.h"

namespace glassbench::raster_detail {

// Interleaved float vertices: world position (3) then unit outward normal (3); indices
// counter-clockwise seen from outside (raster.h).
using GpuMesh = RasterMesh;

// The mesh's positions and normals rounded to float, its triangles as they are.
GpuMesh gpu_mesh(const TriangleMesh& mesh);

// A camera-facing quad that covers the sphere's whole silhouette: it lies in the plane
// perpendicular to eye->centre through the sphere point nearest the eye, and spans the cone of
// rays tangent to the sphere (half-angle asin(r/d)), enlarged by 1%.
GpuMesh silhouette_proxy(const SphereSettings& sphere, const glm::dvec3& eye);

// The mesh as sphere.vert takes it, indexed: vertices of 21 floats, the vertex's position, then a
// triangle's three corner positions and their three normals, which sphere.vert passes on flat.
// Flat varyings come from a triangle's last (provoking) vertex, so each triangle gets its own
// vertex, holding its corners in mesh.indices' order, at the corner whose point was copied longest
// ago; the corners are rotated (winding kept) to put it last. The other two corners index their
// point's newest copy if it is fewer than kCornerReuse vertices old, else a new copy. Vertices
// then come in the order triangles use them, as a rasteriser's post-transform cache of recent
// vertices needs: llvmpipe shades about one vertex per triangle (docs/raster.md, Geometry).
// The triangles are mesh.indices', so the frame is the same as drawing every triangle's three
// vertices unindexed. With mesh.thickness, each vertex also carries the triangle's three corners'
// d_N (24 floats).
struct CornerMesh {
    std::vector<float> vertices;
    std::vector<unsigned> indices;
    int floats = 21;  // per vertex
};
CornerMesh corner_mesh(const GpuMesh& mesh);
constexpr int kCornerVertexFloats = 21;
constexpr int kCornerThicknessFloats = 24;
// How many vertices old a copy of a point may be and still be indexed: within the 32 entries of a
// typical post-transform cache (llvmpipe's holds more; 16 to 256 all give the same counts).
constexpr unsigned kCornerReuse = 32;

// A sphere around each object: a sphere object itself, a mesh's box centre and half-diagonal.
// `meshes` as RenderAssets::meshes (null when the scene has no mesh object).
std::vector<SphereSettings> bounding_spheres(const Scene& scene, const std::vector<TriangleMesh>* meshes);
// Every object's bounds seen from `eye` (object_bounds, mesh_file.h: a mesh's nearest triangle
// point in double), which the depth planes are made of (depth_planes, validate.h). Throws Error
// for a mesh object `meshes` does not hold.
std::vector<ObjectBounds> bounds_seen_from(const Scene& scene, const std::vector<TriangleMesh>* meshes, const glm::dvec3& eye);

}  // namespace glassbench::raster_detail
