#include "programs.h"

#include <algorithm>
#include <cctype>
#include <variant>

#include <fmt/format.h>
#include <glm/gtc/matrix_inverse.hpp>

#include "glassbench/scene/camera.h"
#include "glassbench/core/error.h"
#include "glassbench/raster/raster.h"
#include "sphere_geometry.h"

namespace glassbench {

ShaderProgramSource raster_program_source_es300(const Scene& scene, const UserShader* user_shader, std::size_t object) {
    using namespace raster_detail;
    if (scene.raster.method == "background")
        return {assemble(background_vertex(ShaderTarget::es300)), assemble(background_fragment(ShaderTarget::es300))};
    return {assemble(sphere_vertex(ShaderTarget::es300, scene.raster.method)), assemble(sphere_fragment(scene, ShaderTarget::es300, object, user_shader))};
}

ShaderProgramSource raster_back_face_source_es300(const Scene& scene, std::size_t object) {
    using namespace raster_detail;
    return {assemble(sphere_vertex(ShaderTarget::es300)), assemble(back_face_fragment(scene, ShaderTarget::es300, object))};
}

std::vector<ObjectUniform> raster_object_uniforms(const Scene& scene, std::size_t object) {
    const ObjectSettings& o = scene.objects.at(object);
    const auto& m = o.material;
    const glm::dvec3 ior = m.channel_ior();
    return {
        {"u_center", glm::vec3(o.sphere.center)},  // read by sphere programs only
        {"u_radius", static_cast<float>(o.sphere.radius)},
        {"u_env_center", glm::vec3(scene.environment.center)},
        {"u_env_distance", scene.environment.finite() ? static_cast<float>(scene.environment.distance) : 0.0f},
        {"u_normal_strength", static_cast<float>(m.normal_map.strength)},
        {"u_fresnel_approx", glm::vec3(m.fresnel_approx.bias, m.fresnel_approx.scale, m.fresnel_approx.power)},
        {"u_eta_ratio", static_cast<float>(m.ior_outside / m.ior)},
        {"u_eta_ratios", glm::vec3(m.ior_outside / ior)},
        {"u_channel_ior", glm::vec3(ior)},
        {"u_ior_outside", static_cast<float>(m.ior_outside)},
        {"u_absorption", glm::vec3(m.absorption)},
        {"u_bounces", scene.raster.bounces},
        {"u_mirror", m.kind == MaterialKind::mirror ? 1 : 0},
    };
}

}  // namespace glassbench

namespace glassbench::raster_detail {

namespace {

StageSource stage(ShaderTarget target, std::string defines, std::vector<std::string> files) {
    return StageSource{target == ShaderTarget::gl45 ? "prelude_gl45.glsl" : "prelude_es300.glsl", std::move(defines),
                       std::move(files)};
}

std::string defines(const Scene& scene, std::size_t object) {
    std::string d;
    const auto add = [&](bool on, const char* name) { if (on) d += fmt::format("#define {}\n", name); };
    const ObjectSettings& o = scene.objects.at(object);
    add(o.material.normal_map.enabled(), "GB_NORMAL_MAP");
    add(scene.raster.geometry == GeometryMode::analytic && o.shape == ShapeKind::sphere, "GB_ANALYTIC");
    add(scene.raster.guard_tir, "GB_GUARD_TIR");
    add(o.material.dispersion.has_value(), "GB_DISPERSION");
    add(o.material.polarization == Polarization::average, "GB_POLARIZATION_AVERAGE");
    add(parallax_lookup(scene.raster), "GB_PARALLAX");
    add(scene.raster.method == kDynamicCubeMethod, "GB_DYNAMIC_CUBE");
    add(scene.raster.method == kTwoSidedMethod, "GB_TWO_SIDED");
    return d;
}

// Seed section 2.2: M_tex = inverse(view rotation) * inverse(projection), from clip coordinates
// to the world direction from the eye.
glm::dmat4 m_tex(const Camera& camera, const glm::dmat4& projection) {
    return glm::dmat4(glm::transpose(glm::dmat3(camera.view()))) * glm::inverse(projection);
}

// Window coordinates (gl_FragCoord: pixel centres at half-integers, row 0 at the bottom) to clip
// coordinates, so u_fragcoord_to_ray = M_tex * this turns a fragment position into its eye ray.
glm::dmat4 window_to_clip(int width, int height) {
    glm::dmat4 m(1.0);
    m[0][0] = 2.0 / width;
    m[1][1] = 2.0 / height;
    m[3][0] = -1.0;
    m[3][1] = -1.0;
    return m;
}

// The GLSL text with each comment replaced by a space (newlines kept), so that a commented-out
// definition does not count. By hand, not std::regex: libstdc++'s matcher recurses per character
// and a 1 MiB comment would overflow the stack.
std::string without_comments(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text.compare(i, 2, "//") == 0) {
            while (i < text.size() && text[i] != '\n') ++i;
            out += '\n';
        } else if (text.compare(i, 2, "/*") == 0) {
            const std::size_t end = text.find("*/", i + 2);
            i = end == std::string::npos ? text.size() : end + 1;
            out += ' ';
        } else {
            out += text[i];
        }
    }
    return out;
}

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Whether `code` defines `type name(...) {`: the name as a whole word, the type the word before it,
// parameters, then a body (a prototype alone is not a definition). A wrong parameter list passes
// here and fails to compile at the call (gl_program.cpp names it).
bool defines_function(const std::string& code, const std::string& type, const std::string& name) {
    const auto skip_space = [&](std::size_t i) { while (i < code.size() && std::isspace(static_cast<unsigned char>(code[i]))) ++i; return i; };
    for (std::size_t at = code.find(name); at != std::string::npos; at = code.find(name, at + 1)) {
        const std::size_t end = at + name.size();
        if ((at > 0 && is_identifier_char(code[at - 1])) || (end < code.size() && is_identifier_char(code[end]))) continue;
        std::size_t b = at;
        while (b > 0 && std::isspace(static_cast<unsigned char>(code[b - 1]))) --b;
        if (b < type.size() || code.compare(b - type.size(), type.size(), type) != 0) continue;
        if (b > type.size() && is_identifier_char(code[b - type.size() - 1])) continue;
        std::size_t i = skip_space(end);
        if (i >= code.size() || code[i] != '(') continue;
        const std::size_t close = code.find(')', i);
        if (close == std::string::npos) continue;
        i = skip_space(close + 1);
        if (i < code.size() && code[i] == '{') return true;
    }
    return false;
}

}  // namespace

}  // namespace glassbench::raster_detail

namespace glassbench {

CameraUniforms raster_camera_uniforms(const Scene& scene, const std::vector<TriangleMesh>* meshes) {
    using namespace raster_detail;
    const Camera camera(scene.camera);
    const double aspect = static_cast<double>(scene.camera.width) / scene.camera.height;
    return camera_uniforms(camera, depth_planes(bounds_seen_from(scene, meshes, camera.eye()), scene.camera.fov_y, aspect));
}

}  // namespace glassbench

namespace glassbench::raster_detail {

CameraUniforms camera_uniforms(const Camera& camera, const DepthPlanes& depth) {
    const glm::dmat4 proj = camera.projection(depth.near_plane, depth.far_plane);
    CameraUniforms c;
    c.tex = glm::mat4(m_tex(camera, proj));
    c.view_projection = glm::mat4(proj * camera.view());
    c.fragcoord_to_ray = glm::mat4(m_tex(camera, proj) * window_to_clip(camera.width(), camera.height()));
    c.eye = glm::vec3(camera.eye());
    return c;
}

StageSource background_vertex(ShaderTarget target) { return stage(target, "", {"background.vert"}); }

StageSource background_fragment(ShaderTarget target, BackgroundRays rays) {
    if (rays == BackgroundRays::seed) return stage(target, "", {"background.frag"});
    if (target != ShaderTarget::gl45) throw Error("raster: the exact background needs double precision (GL 4.5)");
    return stage(target, "#define GB_EXACT_BACKGROUND\n", {"background.frag"});
}

StageSource sphere_vertex(ShaderTarget target, const std::string& method) {
    return stage(target, method == kTwoSidedMethod ? "#define GB_TWO_SIDED\n" : "", {"sphere.vert"});
}

StageSource back_face_fragment(const Scene& scene, ShaderTarget target, std::size_t object) {
    const bool analytic = scene.raster.geometry == GeometryMode::analytic && scene.objects.at(object).shape == ShapeKind::sphere;
    return stage(target, analytic ? "#define GB_ANALYTIC\n#define GB_BACK_FACES\n" : "#define GB_BACK_FACES\n",
                 {"sphere_common.glsl", "surface.glsl", "back_faces.glsl"});
}

StageSource sphere_fragment(const Scene& scene, ShaderTarget target, std::size_t object, const UserShader* user) {
    check_raster_method(scene.raster.method, "raster.method");
    if (scene.raster.method == "background") throw Error("raster: the background method has no sphere program");
    if (scene.raster.method == kUserShaderMethod) {
        if (!user) throw Error("raster: method shader was given no user shader");
        check_user_shade_defined(*user);
        // The user's text goes where a method file would, between the interface and shade().
        StageSource s = stage(target, defines(scene, object),
                              {"sphere_common.glsl", "normal_map.glsl", "fresnel.glsl", "surface.glsl",
                               "user_interface.glsl", "user_main.glsl", "sphere_main.glsl"});
        s.user = user;
        s.user_at = 5;
        return s;
    }
    // parallax and dynamic-cube are fresnel-exact with their lookups replaced (GB_PARALLAX,
    // GB_DYNAMIC_CUBE, defines()).
    const bool variant = scene.raster.method == kParallaxMethod || scene.raster.method == kDynamicCubeMethod;
    const std::string program = variant ? "fresnel-exact" : scene.raster.method;
    std::string method = "method_" + program + ".glsl";
    std::replace(method.begin(), method.end(), '-', '_');
    return stage(target, defines(scene, object),
                 {"sphere_common.glsl", "normal_map.glsl", "fresnel.glsl", "surface.glsl", method, "sphere_main.glsl"});
}

void check_user_shade_defined(const UserShader& user) {
    const std::string code = without_comments(user.text);
    if (!defines_function(code, "vec3", "user_shade"))
        throw InputError(user.path + ": defines no function vec3 user_shade(Surface s) (docs/raster.md, \"Your own shader\")");
}

void set_background_uniforms(const GlProgram& program, const CameraUniforms& camera, const glm::mat3& world_to_env) {
    program.set("u_tex", camera.tex);
    program.set("u_world_to_env", world_to_env);
    program.set("u_env", kEnvUnit);
}

void set_exact_background_uniforms(const GlProgram& program, const Camera& frame, int ssaa) {
    program.set("u_forward", frame.forward());
    program.set("u_right", frame.right());
    program.set("u_up", frame.up());
    program.set("u_tan_half_fov", frame.tan_half_fov());
    program.set("u_image_size", glm::ivec2(frame.width() / ssaa, frame.height() / ssaa));
    program.set("u_ssaa", ssaa);
}

void set_camera_uniforms(const GlProgram& program, const CameraUniforms& c) {
    program.set("u_view_projection", c.view_projection);
    program.set("u_fragcoord_to_ray", c.fragcoord_to_ray);
    program.set("u_eye", c.eye);
}

void set_sphere_uniforms(const GlProgram& program, const Scene& scene, std::size_t object, const CameraUniforms& c,
                         const glm::mat3& world_to_env) {
    set_camera_uniforms(program, c);
    for (const ObjectUniform& u : raster_object_uniforms(scene, object))
        std::visit([&](const auto& value) { program.set(u.name.c_str(), value); }, u.value);
    program.set("u_world_to_env", world_to_env);
    program.set("u_env", kEnvUnit);
    program.set("u_normal_map", kNormalMapUnit);
    program.set("u_dynamic_cube", kDynamicCubeUnit);
    program.set("u_back_faces", kBackFaceUnit);
}

}  // namespace glassbench::raster_detail
