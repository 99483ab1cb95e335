// corner_mesh(): the indexed mesh sphere.vert draws must be the mesh's triangles with their
// winding, each triangle's last (provoking) vertex must carry exactly its corners in the mesh's
// order, since the fragment shader reads them from there as flat varyings, and its vertices must
// come in the order the triangles use them, so that llvmpipe shades each about once. Uses the
// raster library's private headers.
#include <gtest/gtest.h>

#include <set>

#include <GL/gl.h>
#include <GL/glext.h>

#include "gl_context.h"
#include "gl_program.h"
#include "gl_resources.h"
#include "sphere_geometry.h"

namespace glassbench::raster_detail {
namespace {

const float* corner_vertex(const CornerMesh& m, unsigned v) { return &m.vertices[kCornerVertexFloats * static_cast<std::size_t>(v)]; }
const float* mesh_vertex(const GpuMesh& m, unsigned v) { return &m.vertices[6 * static_cast<std::size_t>(v)]; }

GpuMesh small_sphere() {
    SphereSettings sphere;
    sphere.segments = 12;
    sphere.rings = 7;
    return gpu_mesh(uv_sphere_mesh(sphere));
}

// The mesh point whose position vertex v of `corners` holds (exact float equality: the data are
// copied, never recomputed), or -1.
int point_of(const CornerMesh& corners, unsigned v, const GpuMesh& mesh, const unsigned* triangle) {
    for (int c = 0; c < 3; ++c)
        if (std::equal(corner_vertex(corners, v), corner_vertex(corners, v) + 3, mesh_vertex(mesh, triangle[c]))) return c;
    return -1;
}

TEST(CornerMesh, SameTrianglesAndWindingAndEachLastVertexCarriesItsOwnTrianglesCorners) {
    for (const GpuMesh& mesh : {small_sphere(), gpu_mesh(torus_mesh(0.7, 0.3, 10, 6))}) {
        const CornerMesh corners = corner_mesh(mesh);
        ASSERT_EQ(corners.indices.size(), mesh.indices.size());
        std::set<unsigned> provoking;
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
            // The drawn corners are the mesh's, rotated: corner k of the draw is corner (r + k) % 3.
            const int r = (point_of(corners, corners.indices[t], mesh, &mesh.indices[t]) + 3) % 3;
            for (int k = 0; k < 3; ++k) EXPECT_EQ(point_of(corners, corners.indices[t + k], mesh, &mesh.indices[t]), (r + k) % 3) << t;
            const float* last = corner_vertex(corners, corners.indices[t + 2]);
            for (int k = 0; k < 3; ++k)
                for (int c = 0; c < 3; ++c) {
                    EXPECT_EQ(last[3 + 3 * k + c], mesh_vertex(mesh, mesh.indices[t + k])[c]) << t;
                    EXPECT_EQ(last[12 + 3 * k + c], mesh_vertex(mesh, mesh.indices[t + k])[3 + c]) << t;
                }
            EXPECT_TRUE(provoking.insert(corners.indices[t + 2]).second) << "triangle " << t / 3 << " shares its last vertex";
        }
    }
}

TEST(CornerMesh, ATrianglesOtherCornersIndexRecentVertices) {
    for (const GpuMesh& mesh : {small_sphere(), gpu_mesh(torus_mesh(0.7, 0.3, 40, 20))}) {
        const CornerMesh corners = corner_mesh(mesh);
        const std::size_t triangles = mesh.indices.size() / 3;
        for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
            for (int k = 0; k < 2; ++k) {
                // At most the two copies this triangle makes come between the newest kCornerReuse
                // vertices it looks at and its own, which is the newest.
                const long long age = static_cast<long long>(corners.indices[t + 2]) - corners.indices[t + k];
                EXPECT_GT(age, 0) << "triangle " << t / 3;
                EXPECT_LT(age, kCornerReuse + 2) << "triangle " << t / 3;
            }
        // Each triangle's own vertex, and a fresh copy where a grid row starts again (measured: 1.3
        // per row of the 12-segment sphere, none on the torus, whose rows wrap): under 5% more.
        const std::size_t vertices = corners.vertices.size() / kCornerVertexFloats;
        EXPECT_LT(static_cast<double>(vertices), 1.05 * static_cast<double>(triangles) + 8.0);
    }
}

// llvmpipe keeps recent vertices' results (a post-transform cache of more than kCornerReuse), so
// it runs the vertex shader about once per vertex of the corner mesh. Counted with GL's own
// query, for the raster's default sphere and a 20k-triangle torus. Indexing each point's first
// copy wherever the triangle was, and keeping each triangle's last corner its own, ran it 2.35
// times per triangle on this sphere and 1.16 on this torus (fails here).
TEST(CornerMesh, LlvmpipeRunsTheVertexShaderAboutOncePerTriangle) {
    GlContext context;
    const GlProgram program("count", R"(#version 450 core
layout(location = 0) in vec3 a_position;
void main() { gl_Position = vec4(0.1 * a_position, 1.0); })",
                            "#version 450 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }");
    program.use();
    for (const GpuMesh& mesh : {gpu_mesh(uv_sphere_mesh(SphereSettings{})), gpu_mesh(torus_mesh(0.7, 0.3, 200, 50))}) {
        unsigned vao = 0, buffers[2] = {0, 0};
        const int indices = upload_corner_mesh(mesh, vao, buffers);
        GLuint query = 0;
        glGenQueries(1, &query);
        glBeginQuery(GL_VERTEX_SHADER_INVOCATIONS_ARB, query);
        glBindVertexArray(vao);
        glDrawElements(GL_TRIANGLES, indices, GL_UNSIGNED_INT, nullptr);
        glEndQuery(GL_VERTEX_SHADER_INVOCATIONS_ARB);
        GLuint runs = 0;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &runs);
        // Measured 1.03 (sphere) and 1.01 (torus): the vertices per triangle (the test above).
        EXPECT_LT(runs, 1.1 * indices / 3) << indices / 3 << " triangles";
        glDeleteQueries(1, &query);
        glDeleteVertexArrays(1, &vao);
        glDeleteBuffers(2, buffers);
    }
    check_gl("vertex shader count");
}

}  // namespace
}  // namespace glassbench::raster_detail
