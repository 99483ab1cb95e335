// Method dynamic-cube's cube maps (docs/raster.md, "dynamic-cube"): before each frame every object
// gets its own cube map of the rest of the scene, six 90-degree views from its centre, for
// raster.dynamic_cube.depth levels. Private to the raster library. Depends on GL (hidden in the .cpp).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include <glm/mat3x3.hpp>

#include "gl_program.h"
#include "glassbench/raster/raster.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/triangle_mesh.h"

namespace glassbench::raster_detail {

// One object's pass of the frame: its program and geometry.
struct ObjectPass {
    std::size_t object = 0;
    std::unique_ptr<GlProgram> program;
    unsigned vao = 0, buffers[2] = {0, 0};
    int indices = 0;
};

// The camera uniforms of the six 90-degree views of a size x size cube map from `centre`, in GL's
// face order (+X -X +Y -Y +Z -Z), window (x, y) of each the face's texel (s, t); their depth planes
// (depth_planes) span `others`, the bounds seen from `centre` of the objects the cube holds.
std::array<CameraUniforms, 6> cube_face_uniforms(const glm::dvec3& centre, int size, const std::vector<ObjectBounds>& others);
// Whether any of `sphere` lies inside the frustum of face `face` of a cube map centred on `centre`:
// false only when all of it is outside one of the frustum's side planes or behind the face.
bool sphere_reaches_face(const SphereSettings& sphere, const glm::dvec3& centre, int face);

class DynamicCubes {
public:
    // Allocates the cube maps (one per object, two from depth 2 on: a level reads the one before),
    // the face framebuffer and, for analytic spheres, each one's silhouette proxy as seen from every
    // other object's centre; `passes` are the frame's (their geometry is reused where it does not
    // depend on the viewer). Throws InputError naming raster.dynamic_cube.size beyond the GL cube
    // size or the raster's memory budget.
    DynamicCubes(const Scene& scene, const std::vector<TriangleMesh>* meshes, const std::vector<ObjectPass>& passes,
                 int max_cube_size);
    ~DynamicCubes();
    DynamicCubes(const DynamicCubes&) = delete;
    DynamicCubes& operator=(const DynamicCubes&) = delete;

    // Compiles the programs that level 1 draws the other objects with: fresnel-exact with each
    // object's switches, looking up the environment.
    void build_programs(const Scene& scene);
    // Their material and environment uniforms (the view's are set per face).
    void set_uniforms(const Scene& scene, const glm::mat3& world_to_env) const;
    // Renders every level into the cubes. Each face draws the background (the seed's quad, with
    // `background_vao`), then every object but the viewer: with the level-1 programs at level 1,
    // with its frame pass and its own cube of the level before from level 2 on. Leaves the face
    // framebuffer bound and the view uniforms of `passes` set back to `frame`.
    void render(const std::vector<ObjectPass>& passes, unsigned background_vao, const CameraUniforms& frame) const;
    // The cube of the last level for object `object`, what the frame's pass of it samples.
    unsigned texture(std::size_t object) const;

private:
    // Geometry of object j seen from object i's centre: a silhouette proxy of its own, or (vao 0)
    // the frame pass's.
    struct View {
        unsigned vao = 0, buffers[2] = {0, 0};
        int indices = 0;
    };
    void draw_face(std::size_t viewer, int face, int level, const std::vector<ObjectPass>& passes,
                   unsigned background_vao) const;
    // Which of the two sets of cubes level l (1 ... depth) is drawn into.
    static int slot(int level) { return (level - 1) % 2; }

    std::size_t m_objects = 0;
    int m_size = 0, m_depth = 0;
    std::vector<unsigned> m_textures[2];              // [slot(level)][object]
    std::vector<std::array<CubeFaceView, 6>> m_faces;  // [viewer][face]
    std::vector<View> m_views;                        // [viewer * objects + object]
    std::vector<std::unique_ptr<GlProgram>> m_level1;  // [object]
    std::unique_ptr<GlProgram> m_background;           // the faces' background: the seed's quad
    unsigned m_fbo = 0, m_depth_rb = 0;
};

}  // namespace glassbench::raster_detail
