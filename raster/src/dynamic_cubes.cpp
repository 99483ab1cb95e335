#include "dynamic_cubes.h"

#include <cmath>

#include <GL/gl.h>
#include <GL/glext.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "gl_context.h"
#include "gl_resources.h"
#include "glassbench/core/error.h"
#include "glassbench/scene/camera.h"
#include "programs.h"
#include "sphere_geometry.h"

namespace glassbench::raster_detail {

namespace {

// The cube maps share the frame's budget of host memory on llvmpipe (raster_renderer.cpp).
constexpr double kMaxCubeBytes = 4.0 * (1 << 30);

// GL's cube faces in order +X -X +Y -Y +Z -Z (OpenGL 4.5 section 8.13, table 8.19): the major axis
// and the world direction of the face's t (window +y when drawing into it). A camera looking along
// the major axis with t as its up vector has s as its right vector, so window (x, y) of a face
// drawn with it is texel (s, t) of the face: the lookup texture(cube, d) finds what d saw.
struct FaceAxes {
    glm::dvec3 major, t;
};
const FaceAxes kFaceAxes[6] = {{{1, 0, 0}, {0, -1, 0}}, {{-1, 0, 0}, {0, -1, 0}}, {{0, 1, 0}, {0, 0, 1}},
                               {{0, -1, 0}, {0, 0, -1}}, {{0, 0, 1}, {0, -1, 0}}, {{0, 0, -1}, {0, -1, 0}}};

void check_size(const Scene& scene, int textures, int max_cube_size) {
    const int size = scene.raster.dynamic_cube.size;
    if (size > max_cube_size)
        throw InputError(fmt::format("{}: raster.dynamic_cube.size: {} exceeds GL_MAX_CUBE_MAP_TEXTURE_SIZE = {}", scene.source, size,
                                     max_cube_size));
    const double bytes = 96.0 * size * size * textures;  // six RGBA32F faces
    if (bytes > kMaxCubeBytes)
        throw InputError(fmt::format("{}: raster.dynamic_cube.size: {} cube maps of {} texels a side need {:.1f} GiB (limit {:.0f} GiB)",
                                     scene.source, textures, size, bytes / (1 << 30), kMaxCubeBytes / (1 << 30)));
}

}  // namespace

std::array<CameraUniforms, 6> cube_face_uniforms(const glm::dvec3& centre, int size, const std::vector<ObjectBounds>& others) {
    std::array<CameraUniforms, 6> faces;
    const DepthPlanes depth = others.empty() ? DepthPlanes{1.0, 2.0} : depth_planes(others, 90.0, 1.0);
    for (int f = 0; f < 6; ++f) {
        CameraSettings view;
        view.eye = centre;
        view.target = centre + kFaceAxes[f].major;
        view.up = kFaceAxes[f].t;
        view.fov_y = 90.0;
        view.width = view.height = size;
        faces[f] = camera_uniforms(Camera(view), depth);
    }
    return faces;
}

bool sphere_reaches_face(const SphereSettings& sphere, const glm::dvec3& centre, int face) {
    // The face's frustum is |d . s| <= d . m and |d . t| <= d . m: four planes through its centre
    // with unit inward normals (m +- s) / sqrt 2 and (m +- t) / sqrt 2. A sphere lies wholly outside
    // when its centre is more than its radius behind one of them, or behind the face itself.
    const glm::dvec3 d = sphere.center - centre, m = kFaceAxes[face].major, t = kFaceAxes[face].t, s = glm::cross(m, t);
    const double r = sphere.radius, reach = std::sqrt(2.0) * r;
    if (glm::dot(d, m) < -r) return false;
    for (const glm::dvec3& side : {s, -s, t, -t})
        if (glm::dot(d, m + side) < -reach) return false;
    return true;
}

}  // namespace glassbench::raster_detail

namespace glassbench {

std::vector<std::array<CubeFaceView, 6>> raster_cube_faces(const Scene& scene, const std::vector<TriangleMesh>* meshes) {
    const std::vector<SphereSettings> bounds = raster_detail::bounding_spheres(scene, meshes);
    std::vector<std::array<CubeFaceView, 6>> views(bounds.size());
    for (std::size_t i = 0; i < bounds.size(); ++i) {
        const std::vector<ObjectBounds> seen = raster_detail::bounds_seen_from(scene, meshes, bounds[i].center);
        std::vector<ObjectBounds> others;
        for (std::size_t j = 0; j < bounds.size(); ++j)
            // An object round the centre (a sphere in a torus's hole, seen from the torus's centre)
            // shows the cube only its back faces, which are culled: it sets no depth plane.
            if (j != i && seen[j].eye_gap > 0.0) others.push_back(seen[j]);
        const auto cameras = raster_detail::cube_face_uniforms(bounds[i].center, scene.raster.dynamic_cube.size, others);
        for (int f = 0; f < 6; ++f) {
            views[i][f].camera = cameras[f];
            for (std::size_t j = 0; j < bounds.size(); ++j)
                if (j != i && raster_detail::sphere_reaches_face(bounds[j], bounds[i].center, f)) views[i][f].objects.push_back(j);
        }
    }
    return views;
}

}  // namespace glassbench

namespace glassbench::raster_detail {

DynamicCubes::DynamicCubes(const Scene& scene, const std::vector<TriangleMesh>* meshes, const std::vector<ObjectPass>& passes,
                           int max_cube_size)
    : m_objects(passes.size()), m_size(scene.raster.dynamic_cube.size), m_depth(scene.raster.dynamic_cube.depth) {
    const int levels = m_depth > 1 ? 2 : 1;
    check_size(scene, levels * static_cast<int>(m_objects), max_cube_size);
    const std::vector<SphereSettings> bounds = bounding_spheres(scene, meshes);
    m_faces = raster_cube_faces(scene, meshes);
    m_views.resize(m_objects * m_objects);
    for (std::size_t i = 0; i < m_objects; ++i)
        for (std::size_t j = 0; j < m_objects; ++j) {
            // An analytic sphere's proxy faces the eye: each viewer needs its own.
            const ObjectSettings& o = scene.objects[j];
            if (j == i || scene.raster.geometry != GeometryMode::analytic || o.shape != ShapeKind::sphere) continue;
            View& v = m_views[i * m_objects + j];
            v.indices = upload_corner_mesh(silhouette_proxy(o.sphere, bounds[i].center), v.vao, v.buffers);
        }
    for (int l = 0; l < levels; ++l)
        for (std::size_t i = 0; i < m_objects; ++i) m_textures[l].push_back(empty_cube_map(m_size, kDynamicCubeUnit));
    glGenFramebuffers(1, &m_fbo);
    glGenRenderbuffers(1, &m_depth_rb);
    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    glBindRenderbuffer(GL_RENDERBUFFER, m_depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, m_size, m_size);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_depth_rb);
    check_gl("dynamic cube maps' creation");
}

DynamicCubes::~DynamicCubes() {
    m_level1.clear();
    for (View& v : m_views)
        if (v.vao) {
            glDeleteVertexArrays(1, &v.vao);
            glDeleteBuffers(2, v.buffers);
        }
    for (auto& level : m_textures) glDeleteTextures(static_cast<int>(level.size()), level.data());
    glDeleteRenderbuffers(1, &m_depth_rb);
    glDeleteFramebuffers(1, &m_fbo);
}

void DynamicCubes::build_programs(const Scene& scene) {
    // The faces' background is the seed's quad through each face's M_tex: the frame's own may be the
    // exact background, whose directions follow the frame's camera.
    m_background = std::make_unique<GlProgram>("dynamic-cube background", background_vertex(ShaderTarget::gl45),
                                                background_fragment(ShaderTarget::gl45, BackgroundRays::seed));
    Scene exact = scene;
    exact.raster.method = kDynamicCubeFirstLevelMethod;
    for (std::size_t j = 0; j < m_objects; ++j)
        m_level1.push_back(std::make_unique<GlProgram>("dynamic-cube level 1 (fresnel-exact)", sphere_vertex(ShaderTarget::gl45),
                                                       sphere_fragment(exact, ShaderTarget::gl45, j)));
}

void DynamicCubes::set_uniforms(const Scene& scene, const glm::mat3& world_to_env) const {
    // Any view will do: draw_face sets each face's.
    set_background_uniforms(*m_background, m_faces[0][0].camera, world_to_env);
    for (std::size_t j = 0; j < m_objects; ++j) set_sphere_uniforms(*m_level1[j], scene, j, m_faces[0][0].camera, world_to_env);
}

void DynamicCubes::draw_face(std::size_t viewer, int face, int level, const std::vector<ObjectPass>& passes,
                             unsigned background_vao) const {
    const GlProgram& background = *m_background;
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + face,
                           m_textures[slot(level)][viewer], 0);
    const float far_depth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &far_depth);
    const CameraUniforms& view = m_faces[viewer][face].camera;
    glDisable(GL_DEPTH_TEST);
    background.set("u_tex", view.tex);
    background.use();
    glBindVertexArray(background_vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glEnable(GL_DEPTH_TEST);
    glActiveTexture(GL_TEXTURE0 + kDynamicCubeUnit);
    for (const std::size_t j : m_faces[viewer][face].objects) {
        // Level 1 shades with the environment; later levels with object j's cube of the level before
        // (the other of the two sets, so no cube is read while drawn into).
        const GlProgram& program = level == 1 ? *m_level1[j] : *passes[j].program;
        glBindTexture(GL_TEXTURE_CUBE_MAP, level == 1 ? 0 : m_textures[slot(level - 1)][j]);
        set_camera_uniforms(program, view);
        program.use();
        const View& v = m_views[viewer * m_objects + j];
        glBindVertexArray(v.vao ? v.vao : passes[j].vao);
        glDrawElements(GL_TRIANGLES, v.vao ? v.indices : passes[j].indices, GL_UNSIGNED_INT, nullptr);
    }
}

void DynamicCubes::render(const std::vector<ObjectPass>& passes, unsigned background_vao, const CameraUniforms& frame) const {
    glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    glViewport(0, 0, m_size, m_size);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    for (int level = 1; level <= m_depth; ++level)
        for (std::size_t i = 0; i < m_objects; ++i)
            for (int face = 0; face < 6; ++face) draw_face(i, face, level, passes, background_vao);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    for (const ObjectPass& p : passes) set_camera_uniforms(*p.program, frame);
    check_gl("dynamic cube maps");
}

unsigned DynamicCubes::texture(std::size_t object) const { return m_textures[slot(m_depth)][object]; }

}  // namespace glassbench::raster_detail
