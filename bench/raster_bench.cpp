// Benchmarks of the raster approximation against a bare GL program drawing the same frame, per
// method at 512^2 and 1024^2, MSAA 1 and 4. One benchmark run creates both (each in its own OSMesa
// context), times their first frames apart (llvmpipe compiles shaders at the first draw), then
// alternates a raster frame (draw + read-back into an Image) and a bare frame many times: each
// pair's ratio is measured within a fraction of a second, so the load of a shared machine, which
// changes over seconds, largely cancels. Reported: the median and quartiles of the per-pair ratios
// and the median frame times.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>

#include "dynamic_cubes.h"
#include "gl_context.h"
#include "gl_program.h"
#include "gl_resources.h"
#include "glassbench/core/error.h"
#include "glassbench/raster/raster.h"
#include "glassbench/scene/mesh_file.h"
#include "glassbench/scene/scene_file.h"
#include "glassbench/scene/triangle_mesh.h"
#include "glassbench/scene/user_shader.h"
#include "glassbench/scene/validate.h"
#include "programs.h"
#include "shader_sources.h"
#include "sphere_geometry.h"

namespace {

using namespace glassbench;
using namespace glassbench::raster_detail;

// Frame pairs per benchmark run, more for the short 512^2 frames, whose ratios scatter more; the
// quartiles of the ratios are reported, so the spread shows whether this was enough.
constexpr int kPairs512 = 48;
constexpr int kPairs1024 = 24;

const Scene& base_scene() {
    static const Scene scene = load_scene(std::string(GLASSBENCH_SOURCE_DIR) + "/assets/scenes/courtyard_fresnel.json");
    return scene;
}

const Environment& environment() {
    static const Environment env = Environment::load(base_scene());
    return env;
}

Scene scene_for(const std::string& method, int size, int msaa) {
    Scene s = base_scene();
    s.camera.width = s.camera.height = size;
    s.raster.method = method;
    s.raster.msaa = msaa;
    s.raster.bounces = 8;
    return s;
}

// The bare program's stages. The background: the seed's far-plane quad, colour only. The sphere:
// the method's own shade() (the same embedded files and #defines as the raster's program, so
// both compute the same colours), fed the rasteriser's interpolated position and normal of an
// indexed mesh, with one colour output: what a plain GL program drawing this frame needs.
const char* kBareBackgroundFragment = R"(
uniform samplerCube u_env;
uniform mat3 u_world_to_env;
in vec3 v_direction;
layout(location = 0) out vec4 o_colour;
void main() { o_colour = vec4(texture(u_env, u_world_to_env * v_direction).rgb, 0.0); }
)";
const char* kBareSphereVertex = R"(#version 450 core
uniform mat4 u_view_projection;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_position;
out vec3 v_normal;
void main() {
    v_position = a_position;
    v_normal = a_normal;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";
const char* kBareSphereMain = R"(
in vec3 v_position;
in vec3 v_normal;
layout(location = 0) out vec4 o_colour;
void main() {
#ifdef GB_TWO_SIDED
    g_normal_thickness = 2.0 * u_radius;  // a sphere's d_N
#endif
    o_colour = vec4(shade(v_position, normalize(v_normal)), 1.0);
}
)";
// two-sided's back-face pass in a bare program: the interpolated back face's normal and eye distance.
const char* kBareBackFaceFragment = R"(
uniform vec3 u_eye;
in vec3 v_position;
in vec3 v_normal;
layout(location = 0) out vec4 o_back;
void main() { o_back = vec4(normalize(v_normal), length(v_position - u_eye)); }
)";

// `user`: the user's shader for method "shader", else null.
std::string bare_sphere_fragment(const Scene& scene, std::size_t object, const UserShader* user = nullptr) {
    StageSource stage = sphere_fragment(scene, ShaderTarget::gl45, object, user);
    // Everything but the raster's surface reconstruction and its two-output main(); the user's text
    // keeps its place among the files that stay.
    for (std::size_t k = stage.files.size(); k-- > 0;)
        if (stage.files[k] == "surface.glsl" || stage.files[k] == "sphere_main.glsl") {
            stage.files.erase(stage.files.begin() + static_cast<std::ptrdiff_t>(k));
            if (k < stage.user_at) --stage.user_at;
        }
    return assemble(stage) + kBareSphereMain;
}

// One object of the bare frame: an indexed mesh, position and normal interleaved, the normal
// interpolated by the rasteriser, and the method's program. For dynamic-cube also the fresnel-exact
// program that the cubes draw it with and its cube map.
struct BareObject {
    unsigned vao = 0, buffers[2] = {0, 0};
    GLsizei indices = 0;
    std::unique_ptr<GlProgram> program, level1, back;
    unsigned cube = 0;
    std::array<CubeFaceView, 6> faces;  // the views from its centre and the objects each draws
};

// A plain GL program drawing the raster's frame for `scene`: one RGBA32F colour attachment (alpha =
// coverage) and a depth buffer, multisampled as the scene asks and resolved by one blit, cleared,
// background quad, each object's indexed mesh (none for the background method), one glReadPixels as
// float. For dynamic-cube (depth 1) first each object's cube: per face, a depth clear, the
// background quad and the other objects reaching into it (raster_cube_faces) with fresnel-exact.
// Set-up uses glassbench's helpers; frame() is GL calls only.
class BareFrame {
public:
    // `triangles`: what a one-object scene's pass draws (the scene's UV spheres when null); `user`:
    // the user's shader of method "shader".
    BareFrame(const Scene& scene, const Environment& env, const TriangleMesh* triangles = nullptr, const UserShader* user = nullptr)
        : m_size(scene.camera.width), m_samples(scene.raster.msaa), m_cube_size(scene.raster.dynamic_cube.size) {
        upload_background_quad(m_bg_vao, m_bg_vbo);
        upload_cube_map(env.cube(), 0, kEnvUnit);
        m_background = std::make_unique<GlProgram>("bare background", assemble(background_vertex(ShaderTarget::gl45)),
                                                   std::string(shader_source("prelude_gl45.glsl")) + kBareBackgroundFragment);
        m_camera = raster_camera_uniforms(scene, m_meshes(triangles));
        set_background_uniforms(*m_background, m_camera, env.world_to_env());
        if (scene.raster.method != "background")
            for (std::size_t i = 0; i < scene.objects.size(); ++i) add_object(scene, i, triangles, env, user);
        if (scene.raster.method == kDynamicCubeMethod) make_cubes(scene);
        if (scene.raster.method == kTwoSidedMethod) make_back_target();
        make_targets();
        m_pixels.resize(static_cast<std::size_t>(m_size) * m_size * 4);
        check_gl("bare program set-up");
    }
    ~BareFrame() {
        m_context.make_current();
        glDeleteFramebuffers(4, m_fbo);
        glDeleteRenderbuffers(5, m_rb);
        glDeleteTextures(1, &m_back_texture);
        m_background.reset();
        m_objects.clear();
    }
    BareFrame(const BareFrame&) = delete;
    BareFrame& operator=(const BareFrame&) = delete;

    void frame() {
        m_context.make_current();
        if (m_cube_fbo_used) cube_passes();
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo[0]);
        glViewport(0, 0, m_size, m_size);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        m_background->use();
        glBindVertexArray(m_bg_vao);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glEnable(GL_DEPTH_TEST);
        glActiveTexture(GL_TEXTURE0 + kDynamicCubeUnit);
        for (const BareObject& o : m_objects) {
            if (o.cube) glBindTexture(GL_TEXTURE_CUBE_MAP, o.cube);
            if (o.back) back_pass(o);
            o.program->use();
            glBindVertexArray(o.vao);
            glDrawElements(GL_TRIANGLES, o.indices, GL_UNSIGNED_INT, nullptr);
        }
        glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo[0]);
        if (m_samples > 1) {
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_fbo[1]);
            glBlitFramebuffer(0, 0, m_size, m_size, 0, 0, m_size, m_size, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo[1]);
        }
        glReadPixels(0, 0, m_size, m_size, GL_RGBA, GL_FLOAT, m_pixels.data());
        benchmark::DoNotOptimize(m_pixels.data());
    }

private:
    void add_object(const Scene& scene, std::size_t i, const TriangleMesh* triangles, const Environment& env, const UserShader* user) {
        BareObject& o = m_objects.emplace_back();
        const GpuMesh mesh = gpu_mesh(triangles ? *triangles : uv_sphere_mesh(scene.objects[i].sphere));
        o.indices = static_cast<GLsizei>(mesh.indices.size());
        upload_indexed_mesh(mesh, o.vao, o.buffers);
        o.program = std::make_unique<GlProgram>("bare sphere", kBareSphereVertex, bare_sphere_fragment(scene, i, user));
        set_sphere_uniforms(*o.program, scene, i, m_camera, env.world_to_env());
        if (scene.raster.method == kTwoSidedMethod && scene.objects[i].material.kind != MaterialKind::mirror) {
            o.back = std::make_unique<GlProgram>("bare back faces", kBareSphereVertex,
                                                 std::string(shader_source("prelude_gl45.glsl")) + kBareBackFaceFragment);
            set_camera_uniforms(*o.back, m_camera);
        }
        if (scene.raster.method != kDynamicCubeMethod) return;
        Scene exact = scene;
        exact.raster.method = "fresnel-exact";
        o.level1 = std::make_unique<GlProgram>("bare level 1", kBareSphereVertex, bare_sphere_fragment(exact, i));
        set_sphere_uniforms(*o.level1, exact, i, m_camera, env.world_to_env());
        o.faces = raster_cube_faces(scene, nullptr)[i];  // the raster's own views
        o.cube = empty_cube_map(m_cube_size, kDynamicCubeUnit);
    }

    void make_cubes(const Scene& scene) {
        if (scene.raster.dynamic_cube.depth != 1) throw Error("bench: the bare dynamic-cube frame draws depth 1 only");
        glGenFramebuffers(1, &m_fbo[2]);
        glGenRenderbuffers(1, &m_rb[3]);
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo[2]);
        glBindRenderbuffer(GL_RENDERBUFFER, m_rb[3]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, m_cube_size, m_cube_size);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_rb[3]);
        m_cube_fbo_used = true;
    }

    // two-sided: one frame-sized RGBA32F texture with a depth buffer, each glass object's back faces
    // drawn into it just before its front pass.
    void make_back_target() {
        m_back_texture = upload_texture_2d(m_size, m_size, nullptr, Filter::linear, false, kBackFaceUnit);
        glGenFramebuffers(1, &m_fbo[3]);
        glGenRenderbuffers(1, &m_rb[4]);
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo[3]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_back_texture, 0);
        glBindRenderbuffer(GL_RENDERBUFFER, m_rb[4]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, m_size, m_size);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_rb[4]);
    }

    // Draws `o`'s back faces into the back-face texture and comes back to the frame's framebuffer.
    void back_pass(const BareObject& o) {
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo[3]);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glCullFace(GL_FRONT);
        o.back->use();
        glBindVertexArray(o.vao);
        glDrawElements(GL_TRIANGLES, o.indices, GL_UNSIGNED_INT, nullptr);
        glCullFace(GL_BACK);
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo[0]);
    }

    void cube_passes() {
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo[2]);
        glViewport(0, 0, m_cube_size, m_cube_size);
        for (const BareObject& viewer : m_objects)
            for (int f = 0; f < 6; ++f) {
                const CubeFaceView& face = viewer.faces[f];
                glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, viewer.cube, 0);
                glClear(GL_DEPTH_BUFFER_BIT);
                glDisable(GL_DEPTH_TEST);
                m_background->set("u_tex", face.camera.tex);
                m_background->use();
                glBindVertexArray(m_bg_vao);
                glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
                glEnable(GL_DEPTH_TEST);
                for (const std::size_t j : face.objects) {
                    const BareObject& o = m_objects[j];
                    set_camera_uniforms(*o.level1, face.camera);
                    o.level1->use();
                    glBindVertexArray(o.vao);
                    glDrawElements(GL_TRIANGLES, o.indices, GL_UNSIGNED_INT, nullptr);
                }
            }
        m_background->set("u_tex", m_camera.tex);
    }

    void make_targets() {
        glGenFramebuffers(2, m_fbo);
        glGenRenderbuffers(3, m_rb);
        const GLsizei samples = m_samples > 1 ? m_samples : 0;
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo[0]);
        glBindRenderbuffer(GL_RENDERBUFFER, m_rb[0]);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA32F, m_size, m_size);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_rb[0]);
        glBindRenderbuffer(GL_RENDERBUFFER, m_rb[1]);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT32F, m_size, m_size);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_rb[1]);
        glBindFramebuffer(GL_FRAMEBUFFER, m_fbo[1]);
        glBindRenderbuffer(GL_RENDERBUFFER, m_rb[2]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, m_size, m_size);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_rb[2]);
        glEnable(GL_CULL_FACE);
        glDepthFunc(GL_LESS);
    }

    // The depth range of a mesh scene spans its triangles (raster_camera_uniforms' meshes).
    const std::vector<TriangleMesh>* m_meshes(const TriangleMesh* triangles) {
        if (triangles) m_mesh_list = {*triangles};
        return triangles ? &m_mesh_list : nullptr;
    }

    GlContext m_context;
    std::vector<TriangleMesh> m_mesh_list;
    int m_size, m_samples, m_cube_size;
    bool m_cube_fbo_used = false;
    CameraUniforms m_camera;
    unsigned m_bg_vao = 0, m_bg_vbo = 0;
    std::unique_ptr<GlProgram> m_background;
    std::vector<BareObject> m_objects;
    GLuint m_fbo[4] = {0, 0, 0, 0}, m_rb[5] = {0, 0, 0, 0, 0};  // frame, resolve, cube face, back faces
    GLuint m_back_texture = 0;
    std::vector<float> m_pixels;
};

template <typename F>
double milliseconds(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The q-quantile of v (nearest rank); v is reordered.
double quantile(std::vector<double>& v, double q) {
    const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1) + 0.5);
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[static_cast<std::size_t>(k)];
}

// The default scene's glass as a closed mesh of 99,856 triangles (the torus generator at 316 x 158).
struct MeshScene {
    Scene scene;
    std::vector<TriangleMesh> meshes;
};
MeshScene torus_scene(const std::string& method, int size, int msaa) {
    MeshScene m{scene_for(method, size, msaa), {}};
    ObjectSettings& o = m.scene.objects.front();
    o.shape = ShapeKind::mesh;
    o.mesh.file = "torus (generated)";
    o.mesh.transform.rotate_deg = glm::dvec3(70.0, 0.0, 0.0);
    m.scene.objects_listed = true;
    m.meshes = {place_mesh(torus_mesh(0.7, 0.3, 316, 158), o.mesh)};
    return m;
}

void time_pairs(benchmark::State& state, RasterRenderer& renderer, BareFrame& bare);

void BM_RasterFrame(benchmark::State& state, const std::string& method) {
    const Scene scene = scene_for(method, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    RasterRenderer renderer(scene, environment());
    BareFrame bare(scene, environment());
    time_pairs(state, renderer, bare);
}

// The user's shader (the docs' example, the seed's fresnel as a user shader) against a bare program
// running the same user_shade() (issue #19's floor: every method within 1.2x).
void BM_RasterShader(benchmark::State& state) {
    Scene scene = scene_for(kUserShaderMethod, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    scene.raster.shader = std::string(GLASSBENCH_SOURCE_DIR) + "/assets/shaders/fresnel.glsl";
    const UserShader user = read_user_shader(scene.raster.shader);
    RasterRenderer renderer(scene, RenderAssets(environment(), nullptr, nullptr, &user));
    BareFrame bare(scene, environment(), nullptr, &user);
    time_pairs(state, renderer, bare);
}

// A 100k-triangle closed mesh against a bare program drawing the same triangles (issue #18's
// floor: a frame within 1.2x).
void BM_RasterTorus100k(benchmark::State& state, const std::string& method) {
    const MeshScene m = torus_scene(method, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    RasterRenderer renderer(m.scene, RenderAssets(environment(), nullptr, &m.meshes));
    BareFrame bare(m.scene, environment(), &m.meshes.front());
    state.counters["triangles"] = double(m.meshes.front().triangles.size());
    time_pairs(state, renderer, bare);
}

// A shipped scene (assets/scenes/NAME) and its environment, loaded once per name.
struct AssetScene {
    Scene scene;
    Environment env;
};
const AssetScene& asset_scene(const std::string& name) {
    static std::map<std::string, std::unique_ptr<AssetScene>> loaded;
    std::unique_ptr<AssetScene>& a = loaded[name];
    if (!a) {
        Scene s = load_scene(std::string(GLASSBENCH_SOURCE_DIR) + "/assets/scenes/" + name);
        Environment env = Environment::load(s);
        a = std::make_unique<AssetScene>(AssetScene{std::move(s), std::move(env)});
    }
    return *a;
}

// asset_scene(name) at the benchmark's size (range 0, square) and MSAA (range 1) with `method`.
Scene asset_scene_for(const std::string& name, const benchmark::State& state, const std::string& method) {
    Scene s = asset_scene(name).scene;
    s.camera.width = s.camera.height = static_cast<int>(state.range(0));
    s.raster.msaa = static_cast<int>(state.range(1));
    s.raster.method = method;
    return s;
}

// glass_beside_chrome (a glass and a mirror sphere side by side) with fresnel-exact or
// dynamic-cube at cube size `cube` (depth 1), against a bare program doing the same passes.
void BM_RasterPair(benchmark::State& state, const std::string& method) {
    Scene s = asset_scene_for("glass_beside_chrome.json", state, method);
    s.raster.dynamic_cube.size = static_cast<int>(state.range(2));
    const Environment& env = asset_scene("glass_beside_chrome.json").env;
    RasterRenderer renderer(s, env);
    BareFrame bare(s, env);
    time_pairs(state, renderer, bare);
}

// assets/scenes/nearby_room.json (the glass 5 radii inside a finite environment sphere) with
// `method`, every lookup parallax-corrected when `corrected` (raster.parallax; method parallax
// always is), against a bare program running the same shade() (issue #19's floor).
void BM_RasterNearby(benchmark::State& state, const std::string& method, bool corrected) {
    Scene s = asset_scene_for("nearby_room.json", state, method);
    s.raster.parallax = corrected;
    s.raster.bounces = 8;
    const Environment& env = asset_scene("nearby_room.json").env;
    RasterRenderer renderer(s, env);
    BareFrame bare(s, env);
    time_pairs(state, renderer, bare);
}

void time_pairs(benchmark::State& state, RasterRenderer& renderer, BareFrame& bare) {
    Image image;
    const auto raster_frame = [&] { renderer.render_into(image); benchmark::DoNotOptimize(image.pixels.data()); };
    state.counters["first_frame_ms"] = milliseconds(raster_frame);
    state.counters["bare_first_frame_ms"] = milliseconds([&] { bare.frame(); });
    std::vector<double> raster_ms, bare_ms, ratio;
    bool raster_first = true;
    for (auto _ : state) {
        // Alternating which of the two goes first cancels a drift of the load within a pair.
        const double r0 = raster_first ? milliseconds(raster_frame) : 0.0;
        const double b = milliseconds([&] { bare.frame(); });
        const double r = raster_first ? r0 : milliseconds(raster_frame);
        raster_first = !raster_first;
        state.SetIterationTime(r / 1000.0);
        raster_ms.push_back(r);
        bare_ms.push_back(b);
        ratio.push_back(r / b);
    }
    state.counters["raster_ms"] = quantile(raster_ms, 0.5);
    state.counters["bare_ms"] = quantile(bare_ms, 0.5);
    state.counters["ratio"] = quantile(ratio, 0.5);
    state.counters["ratio_q1"] = quantile(ratio, 0.25);
    state.counters["ratio_q3"] = quantile(ratio, 0.75);
}

void frame_args(benchmark::internal::Benchmark* b, int size, int pairs) {
    b->ArgNames({"size", "msaa"})->Args({size, 1})->Args({size, 4});
    b->Unit(benchmark::kMillisecond)->Iterations(pairs)->UseManualTime();
}

// Each method at 512^2 and at 1024^2.
#define GLASSBENCH_RASTER_FRAME(name, method)                                                                       \
    BENCHMARK_CAPTURE(BM_RasterFrame, name, std::string(method))->Apply([](auto* b) { frame_args(b, 512, kPairs512); }); \
    BENCHMARK_CAPTURE(BM_RasterFrame, name, std::string(method))->Apply([](auto* b) { frame_args(b, 1024, kPairs1024); })

GLASSBENCH_RASTER_FRAME(background, "background");
GLASSBENCH_RASTER_FRAME(normal, "normal");
GLASSBENCH_RASTER_FRAME(reflect, "reflect");
GLASSBENCH_RASTER_FRAME(refract, "refract");
GLASSBENCH_RASTER_FRAME(fresnel, "fresnel");
GLASSBENCH_RASTER_FRAME(dispersion, "dispersion");
GLASSBENCH_RASTER_FRAME(fresnel_exact, "fresnel-exact");
GLASSBENCH_RASTER_FRAME(sphere_exact, "sphere-exact");
GLASSBENCH_RASTER_FRAME(two_sided, "two-sided");
BENCHMARK_CAPTURE(BM_RasterNearby, parallax, std::string("parallax"), false)->Apply([](auto* b) { frame_args(b, 512, kPairs512); });
BENCHMARK_CAPTURE(BM_RasterNearby, sphere_exact_parallax, std::string("sphere-exact"), true)->Apply([](auto* b) { frame_args(b, 512, kPairs512); });
BENCHMARK(BM_RasterShader)->Apply([](auto* b) { frame_args(b, 512, kPairs512); });
BENCHMARK(BM_RasterShader)->Apply([](auto* b) { frame_args(b, 1024, kPairs1024); });
void pair_args(benchmark::internal::Benchmark* b, const std::vector<int>& cubes) {
    b->ArgNames({"size", "msaa", "cube"});
    for (const int cube : cubes) b->Args({512, 1, cube})->Args({512, 4, cube});
    b->Unit(benchmark::kMillisecond)->Iterations(kPairs512)->UseManualTime();
}
BENCHMARK_CAPTURE(BM_RasterPair, fresnel_exact, std::string("fresnel-exact"))->Apply([](auto* b) { pair_args(b, {256}); });
BENCHMARK_CAPTURE(BM_RasterPair, dynamic_cube, std::string("dynamic-cube"))->Apply([](auto* b) { pair_args(b, {128, 256, 512}); });
BENCHMARK_CAPTURE(BM_RasterPair, two_sided, std::string("two-sided"))->Apply([](auto* b) { pair_args(b, {256}); });
BENCHMARK_CAPTURE(BM_RasterTorus100k, fresnel, std::string("fresnel"))->Apply([](auto* b) { frame_args(b, 512, kPairs512); });
BENCHMARK_CAPTURE(BM_RasterTorus100k, fresnel_exact, std::string("fresnel-exact"))->Apply([](auto* b) { frame_args(b, 512, kPairs512); });

}  // namespace

BENCHMARK_MAIN();
