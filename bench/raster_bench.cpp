// Benchmarks of the raster approximation: median frame time (draw + read-back into an Image) per
// method at 512^2 and 1024^2, MSAA 1 and 4, with the first frame (llvmpipe compiles shaders at the
// first draw) reported apart as the counter first_frame_ms; and a bare GL program drawing the
// same seed fresnel frame with no glassbench code in its frame loop, for the overhead ratio.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <vector>

#include <GL/gl.h>
#include <GL/glext.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl_context.h"
#include "gl_resources.h"
#include "glassbench/camera.h"
#include "glassbench/raster.h"
#include "glassbench/scene_file.h"
#include "sphere_geometry.h"

namespace {

using namespace glassbench;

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

double milliseconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void BM_RasterFrame(benchmark::State& state, const std::string& method) {
    RasterRenderer renderer(scene_for(method, static_cast<int>(state.range(0)), static_cast<int>(state.range(1))));
    renderer.set_environment(environment());
    Image image;
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render_into(image);
    state.counters["first_frame_ms"] = milliseconds_since(t0);
    for (auto _ : state) {
        renderer.render_into(image);
        benchmark::DoNotOptimize(image.pixels.data());
    }
}

// The bare program: the seed's fresnel frame (background quad + UV-sphere mesh, RGBA32F FBO,
// glReadPixels) with the GL calls written out and nothing else per frame.
const char* kBareVertex = R"(#version 450 core
uniform mat4 u_vp; uniform mat4 u_tex; uniform int u_bg;
layout(location = 0) in vec4 a_pos; layout(location = 1) in vec3 a_normal;
out vec3 v_pos; out vec3 v_normal; out vec3 v_dir;
void main() {
    if (u_bg != 0) { gl_Position = a_pos; v_dir = (u_tex * a_pos).xyz; }
    else { gl_Position = u_vp * vec4(a_pos.xyz, 1.0); v_pos = a_pos.xyz; v_normal = a_normal; }
})";
const char* kBareFragment = R"(#version 450 core
uniform samplerCube u_env; uniform vec3 u_eye; uniform int u_bg; uniform float u_eta; uniform vec3 u_f;
in vec3 v_pos; in vec3 v_normal; in vec3 v_dir; out vec4 o;
void main() {
    if (u_bg != 0) { o = vec4(texture(u_env, v_dir).rgb, 0.0); return; }
    vec3 n = normalize(v_normal), i = normalize(v_pos - u_eye);
    float k = clamp(u_f.x + u_f.y * pow(1.0 + dot(i, n), u_f.z), 0.0, 1.0);
    o = vec4(mix(texture(u_env, refract(i, n, u_eta)).rgb, texture(u_env, reflect(i, n)).rgb, k), 1.0);
})";

GLuint bare_program() {
    const GLuint p = glCreateProgram();
    for (auto [type, src] : {std::pair{GL_VERTEX_SHADER, kBareVertex}, std::pair{GL_FRAGMENT_SHADER, kBareFragment}}) {
        const GLuint sh = glCreateShader(type);
        glShaderSource(sh, 1, &src, nullptr);
        glCompileShader(sh);
        glAttachShader(p, sh);
        glDeleteShader(sh);
    }
    glLinkProgram(p);
    return p;
}

// The bare program's mesh as a plain GL program would upload it: indexed, position and normal
// interleaved (attributes 0 and 1), the normal interpolated by the rasteriser.
void upload_indexed_mesh(const raster_detail::TriangleMesh& mesh, unsigned& vao, unsigned buffers[2]) {
    glGenVertexArrays(1, &vao);
    glGenBuffers(2, buffers);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)), mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(unsigned)), mesh.indices.data(), GL_STATIC_DRAW);
    for (unsigned a = 0; a < 2; ++a) {
        glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * a * sizeof(float)));
        glEnableVertexAttribArray(a);
    }
    glBindVertexArray(0);
}

void BM_BareGlFresnelFrame(benchmark::State& state) {
    const int size = static_cast<int>(state.range(0)), samples = static_cast<int>(state.range(1));
    const Scene s = scene_for("fresnel", size, samples);
    raster_detail::GlContext context;
    const Camera camera(s.camera);
    const auto depth = raster_detail::depth_range(s.sphere, camera.eye());
    const glm::dmat4 view = camera.view(), proj = camera.projection(depth.near_plane, depth.far_plane);
    unsigned bg_vao, bg_vbo, vao, buffers[2];
    const auto mesh = raster_detail::uv_sphere_mesh(s.sphere);
    raster_detail::upload_background_quad(bg_vao, bg_vbo);
    upload_indexed_mesh(mesh, vao, buffers);
    raster_detail::upload_cube_map(environment().cube(), 0, 0);
    const GLuint program = bare_program();
    glUseProgram(program);
    const glm::mat4 vp(proj * view), tex(glm::dmat4(glm::transpose(glm::dmat3(view))) * glm::inverse(proj));
    glUniformMatrix4fv(glGetUniformLocation(program, "u_vp"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniformMatrix4fv(glGetUniformLocation(program, "u_tex"), 1, GL_FALSE, glm::value_ptr(tex));
    glUniform3fv(glGetUniformLocation(program, "u_eye"), 1, glm::value_ptr(glm::vec3(camera.eye())));
    glUniform1f(glGetUniformLocation(program, "u_eta"), static_cast<float>(s.material.ior_outside / s.material.ior));
    glUniform3f(glGetUniformLocation(program, "u_f"), 0.1f, 4.0f, 5.0f);
    GLuint fbo[2], rb[3];
    glGenFramebuffers(2, fbo);
    glGenRenderbuffers(3, rb);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_RGBA32F, size, size);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_DEPTH_COMPONENT32F, size, size);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, size, size);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[2]);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glEnable(GL_CULL_FACE);
    glViewport(0, 0, size, size);
    std::vector<float> pixels(static_cast<std::size_t>(size) * size * 4);
    const GLint bg = glGetUniformLocation(program, "u_bg");
    const auto frame = [&] {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        glUniform1i(bg, 1);
        glBindVertexArray(bg_vao);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glEnable(GL_DEPTH_TEST);
        glUniform1i(bg, 0);
        glBindVertexArray(vao);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
        if (samples > 1) {
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
            glBlitFramebuffer(0, 0, size, size, 0, 0, size, size, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo[1]);
        }
        glReadPixels(0, 0, size, size, GL_RGBA, GL_FLOAT, pixels.data());
    };
    const auto t0 = std::chrono::steady_clock::now();
    frame();
    state.counters["first_frame_ms"] = milliseconds_since(t0);
    for (auto _ : state) {
        frame();
        benchmark::DoNotOptimize(pixels.data());
    }
    glDeleteFramebuffers(2, fbo);
    glDeleteRenderbuffers(3, rb);
    glDeleteProgram(program);
}

void frame_args(benchmark::internal::Benchmark* b) {
    b->ArgNames({"size", "msaa"})->Args({512, 1})->Args({512, 4})->Args({1024, 1})->Args({1024, 4});
    b->Unit(benchmark::kMillisecond)->Iterations(6)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();
}

BENCHMARK(BM_BareGlFresnelFrame)->Apply(frame_args);
BENCHMARK_CAPTURE(BM_RasterFrame, fresnel, std::string("fresnel"))->Apply(frame_args);
BENCHMARK_CAPTURE(BM_RasterFrame, background, std::string("background"))->Apply(frame_args);
BENCHMARK_CAPTURE(BM_RasterFrame, normal, std::string("normal"))->Apply(frame_args);
BENCHMARK_CAPTURE(BM_RasterFrame, reflect, std::string("reflect"))->Apply(frame_args);
BENCHMARK_CAPTURE(BM_RasterFrame, refract, std::string("refract"))->Apply(frame_args);
BENCHMARK_CAPTURE(BM_RasterFrame, dispersion, std::string("dispersion"))->Apply(frame_args);
BENCHMARK_CAPTURE(BM_RasterFrame, fresnel_exact, std::string("fresnel-exact"))->Apply(frame_args);
BENCHMARK_CAPTURE(BM_RasterFrame, sphere_exact, std::string("sphere-exact"))->Apply(frame_args);

}  // namespace

BENCHMARK_MAIN();
