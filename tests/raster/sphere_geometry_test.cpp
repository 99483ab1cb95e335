// corner_mesh(): the indexed mesh sphere.vert draws must be the UV-sphere mesh's triangles with
// their corners in order, and each triangle's last (provoking) vertex must carry exactly its
// corners, since the fragment shader reads them from there as flat varyings. Uses the raster
// library's private headers.
#include <gtest/gtest.h>

#include <set>

#include "sphere_geometry.h"

namespace glassbench::raster_detail {
namespace {

const float* corner_vertex(const CornerMesh& m, unsigned v) { return &m.vertices[kCornerVertexFloats * static_cast<std::size_t>(v)]; }
const float* mesh_vertex(const GpuMesh& m, unsigned v) { return &m.vertices[6 * static_cast<std::size_t>(v)]; }

TEST(CornerMesh, SameTrianglesAndEachLastVertexCarriesItsOwnTrianglesCorners) {
    SphereSettings sphere;
    sphere.segments = 12;
    sphere.rings = 7;
    const GpuMesh mesh = gpu_mesh(uv_sphere_mesh(sphere));
    const CornerMesh corners = corner_mesh(mesh);
    ASSERT_EQ(corners.indices.size(), mesh.indices.size());
    std::set<unsigned> provoking;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        // Exact float equality: the data are copied, never recomputed.
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(corner_vertex(corners, corners.indices[t + k])[c], mesh_vertex(mesh, mesh.indices[t + k])[c]) << t;
        const float* last = corner_vertex(corners, corners.indices[t + 2]);
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) {
                EXPECT_EQ(last[3 + 3 * k + c], mesh_vertex(mesh, mesh.indices[t + k])[c]) << t;
                EXPECT_EQ(last[12 + 3 * k + c], mesh_vertex(mesh, mesh.indices[t + k])[3 + c]) << t;
            }
        EXPECT_TRUE(provoking.insert(corners.indices[t + 2]).second) << "triangle " << t / 3 << " shares its last vertex";
    }
    // One vertex per triangle plus the points that end no triangle: fewer than the unindexed 3 per triangle.
    EXPECT_LT(corners.vertices.size() / kCornerVertexFloats, mesh.indices.size() / 3 + mesh.vertices.size() / 6);
}

}  // namespace
}  // namespace glassbench::raster_detail
