#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/core/page_scripts.h"
#include "glassbench/core/rgbe.h"
#include "glassbench/live/live.h"
#include "glassbench/raster/raster.h"
#include "glassbench/scene/validate.h"
#include "glassbench/scene/normal_map.h"
#include "glassbench/scene/triangle_mesh.h"
#include "glassbench/scene/assets.h"
#include "glassbench/scene/user_shader.h"
#include <optional>
#include <variant>
#include "live_data.h"
#include "page_files.h"

namespace glassbench {

using namespace live_detail;

namespace {

// The cube map after the page's RGBE round trip (encode_rgbe, then decode_rgbe as the script does).
CubeMap rgbe_round_trip(const CubeMap& cube) {
    CubeMap out(cube.size());
    for (int f = 0; f < 6; ++f) {
        Image face(cube.size(), cube.size(), {"R", "G", "B"});
        face.pixels.assign(cube.face_data(f).begin(), cube.face_data(f).end());
        const RgbeImage rgbe = encode_rgbe(face, cube.size());
        const TexelSpan<float> dst = out.face_data(f);
        for (std::size_t p = 0; p < dst.size() / 3; ++p) decode_rgbe(&rgbe.bytes[4 * p], &dst[3 * p]);
    }
    return out;
}

nlohmann::json vec_json(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

template <typename T>
std::string base64_of(const std::vector<T>& values) {
    return base64_encode(reinterpret_cast<const std::uint8_t*>(values.data()), values.size() * sizeof(T));
}

// Orbit angles the page's camera table holds: every kOrbitStepDeg over the whole circle, from the
// scene's orbit on. A drag on the page moves kOrbitStepDeg per pixel (live.js).
constexpr double kOrbitStepDeg = 0.5;
constexpr int kOrbitSteps = 720;

// The direction of the offset slider: object 0 moves along world +x, across the usual view.
const glm::dvec3 kOffsetAxis{1.0, 0.0, 0.0};

// Positions each of the page's distance and offset sliders takes between its grid's ends.
constexpr int kSliderSteps = 400;

// One set of camera uniforms as 51 float32: u_tex, u_view_projection, u_fragcoord_to_ray (16 each,
// column-major), u_eye (3).
void push_uniforms(std::vector<float>& table, const CameraUniforms& c) {
    for (const glm::mat4* m : {&c.tex, &c.view_projection, &c.fragcoord_to_ray})
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row) table.push_back((*m)[col][row]);
    for (int i = 0; i < 3; ++i) table.push_back(c.eye[i]);
}

// The raster's camera uniforms (raster_camera_uniforms) at every step of the table.
std::string camera_table(const Scene& scene, const std::vector<TriangleMesh>* meshes) {
    std::vector<float> table;
    table.reserve(51 * kOrbitSteps);
    for (int k = 0; k < kOrbitSteps; ++k) {
        Scene s = scene;
        s.camera.orbit_deg = scene.camera.orbit_deg + kOrbitStepDeg * k;
        push_uniforms(table, raster_camera_uniforms(s, meshes));
    }
    return base64_of(table);
}

// Object k's triangles as the raster uploads them (raster_object_mesh), so the page draws the
// raster's own triangles without a generator of its own: "vertices" holds 6 little-endian float32
// per vertex (position, normal), "triangles" 3 uint32 indices per triangle, "thickness" method
// two-sided's d_N per vertex (float32; the same triangles as every other method's).
nlohmann::json mesh_json(const Scene& scene, std::size_t k, const std::vector<TriangleMesh>* meshes) {
    const RasterMesh mesh = raster_object_mesh(scene, k, meshes);
    Scene two_sided = scene;
    two_sided.raster.method = kTwoSidedMethod;
    const RasterMesh with_thickness = raster_object_mesh(two_sided, k, meshes);
    if (with_thickness.vertices != mesh.vertices || with_thickness.indices != mesh.indices)
        throw Error(fmt::format("live: objects[{}]: method two-sided's triangles differ from the other methods'", k));
    return {{"vertices", base64_of(mesh.vertices)}, {"triangles", base64_of(mesh.indices)},
            {"thickness", base64_of(with_thickness.thickness)}};
}

// Method dynamic-cube's cube views (raster_cube_faces) at every position of the offset slider,
// which moves object 0 and so every cube's view of it: {"size", "depth", "offsets": [lo, hi],
// "steps", "faces": base64 of 51 float32 per [position][object][face], "draws": base64 of
// ceil(objects / 8) bytes per [position][object][face], bit j % 8 of byte j / 8 set when the face
// draws object j}, position k at offset lo + (hi - lo) k / steps. One position (offset 0) without
// an offset slider (an infinitely distant environment).
nlohmann::json dynamic_cube_json(const Scene& scene, const std::vector<TriangleMesh>* meshes, const std::vector<double>& offset_grid) {
    double lo = 0.0, hi = 0.0;
    if (scene.environment.finite())
        for (double x : offset_grid) lo = std::min(lo, x), hi = std::max(hi, x);
    const int steps = hi > lo ? kSliderSteps : 0;
    std::vector<float> table;
    std::vector<std::uint8_t> draws;
    const std::size_t mask_bytes = (scene.objects.size() + 7) / 8;
    for (int k = 0; k <= steps; ++k) {
        const double offset = steps ? lo + (hi - lo) * k / steps : 0.0;
        std::optional<std::vector<TriangleMesh>> moved;
        if (meshes && scene.objects.front().shape == ShapeKind::mesh) {
            // The placed triangles of live_offset_scene's object 0: its transform's translation added.
            moved = *meshes;
            for (glm::dvec3& p : moved->front().positions) p += offset * kOffsetAxis;
        }
        for (const auto& view : raster_cube_faces(live_offset_scene(scene, offset), moved ? &*moved : meshes))
            for (const CubeFaceView& face : view) {
                push_uniforms(table, face.camera);
                const std::size_t at = draws.size();
                draws.resize(at + mask_bytes, 0);
                for (const std::size_t j : face.objects) draws[at + j / 8] |= static_cast<std::uint8_t>(1u << (j % 8));
            }
    }
    return {{"size", scene.raster.dynamic_cube.size}, {"depth", scene.raster.dynamic_cube.depth},
            {"offsets", {lo, hi}}, {"steps", steps}, {"faces", base64_of(table)}, {"draws", base64_of(draws)}};
}

// Object k's uniforms (raster_object_uniforms): {"name": number, [x, y, z] or {"int": n}}.
nlohmann::json uniforms_json(const Scene& scene, std::size_t k) {
    nlohmann::json u = nlohmann::json::object();
    for (const ObjectUniform& x : raster_object_uniforms(scene, k)) {
        if (const int* i = std::get_if<int>(&x.value)) u[x.name] = {{"int", *i}};
        else if (const float* f = std::get_if<float>(&x.value)) u[x.name] = *f;
        else u[x.name] = vec_json(glm::dvec3(std::get<glm::vec3>(x.value)));
    }
    return u;
}

nlohmann::json scene_json(const Scene& s, const glm::mat3& world_to_env, const std::vector<TriangleMesh>* meshes,
                          const std::vector<double>& offset_grid) {
    const auto& m = s.material();
    nlohmann::json rotation;  // column-major, as glUniformMatrix3fv takes it
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) rotation.push_back(world_to_env[c][r]);
    nlohmann::json objects = nlohmann::json::array(), mesh_data = nlohmann::json::array();
    for (std::size_t k = 0; k < s.objects.size(); ++k) {
        mesh_data.push_back(mesh_json(s, k, meshes));
        objects.push_back({{"shape", s.objects[k].shape == ShapeKind::mesh ? "mesh" : "sphere"}, {"mesh", k},
                           {"uniforms", uniforms_json(s, k)}});
    }
    return {{"world_to_env", rotation}, {"bounces", s.raster.bounces},
            {"camera", {{"eye", vec_json(s.camera.eye)}, {"target", vec_json(s.camera.target)}, {"up", vec_json(s.camera.up)},
                        {"fov_y", s.camera.fov_y}, {"orbit_deg", s.camera.orbit_deg},
                        {"table", camera_table(s, meshes)}, {"table_step_deg", kOrbitStepDeg}}},
            {"objects", objects}, {"meshes", mesh_data}, {"offset_axis", vec_json(kOffsetAxis)},
            {"slider_steps", kSliderSteps}, {"dynamic_cube", dynamic_cube_json(s, meshes, offset_grid)},
            {"environment_distance", s.environment.finite() ? s.environment.distance : 0.0},
            {"method", s.raster.method == "background" ? "fresnel" : s.raster.method},
            {"ior", m.ior}, {"ior_outside", m.ior_outside}, {"dispersion_offsets", vec_json(dispersion_offsets(s))},
            {"bias", m.fresnel_approx.bias}, {"scale", m.fresnel_approx.scale}, {"power", m.fresnel_approx.power},
            {"normal_map", m.normal_map.builtin}, {"normal_strength", m.normal_map.strength},
            {"absorption", vec_json(m.absorption)},
            {"rotation_deg", s.environment.rotation_deg}};
}

std::string replace_all(std::string text, const std::string& key, const std::string& value) {
    for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
        text.replace(at, key.size(), value);
    return text;
}

// JSON inside <script type="application/json">: "</" must not appear literally.
std::string script_safe(const std::string& json) { return replace_all(json, "</", "<\\/"); }

}  // namespace

void validate_live_options(const LiveOptions& o) {
    if (o.size < 16 || o.size > 1024) throw InputError(fmt::format("--size: must be in [16, 1024], got {}", o.size));
    if (o.face_size < 8 || o.face_size > 1024)
        throw InputError(fmt::format("--face-size: must be in [8, 1024], got {}", o.face_size));
    for (double ior : o.ior_grid)
        if (!(ior > 1.0 && ior <= 4.0)) throw InputError(fmt::format("--ior-grid: {} is not in (1, 4]", ior));
    for (double d : o.distance_grid)
        if (!(d > 0.0 && d <= 1000.0)) throw InputError(fmt::format("--distance-grid: {} is not in (0, 1000]", d));
    for (double x : o.offset_grid)
        if (!(x >= -1000.0 && x <= 1000.0)) throw InputError(fmt::format("--offset-grid: {} is not in [-1000, 1000]", x));
    if (spp_side(o.spp) == 0) throw InputError(fmt::format("--spp: must be a perfect square, got {}", o.spp));
    for (const auto& path : o.environments)
        if (!std::filesystem::is_regular_file(path)) throw InputError("--env " + path + ": no such file");
}

Scene live_offset_scene(const Scene& scene, double offset) {
    Scene s = scene;
    ObjectSettings& o = s.objects.front();
    if (o.shape == ShapeKind::mesh) o.mesh.transform.translate += offset * kOffsetAxis;
    else o.sphere.center += offset * kOffsetAxis;
    return s;
}

Scene live_scene(const Scene& scene, const LiveOptions& o) {
    Scene s = scene;
    s.camera.width = s.camera.height = o.size;
    s.environment.face_size = o.face_size;
    s.raster.msaa = 1;
    s.raster.geometry = GeometryMode::mesh;
    s.reference.spp = o.spp;
    s.reference.sampling = PixelSampling::grid;  // at spp 1: the pixel centres the page draws
    if (!s.material().normal_map.image.empty())
        throw InputError(scene.source + ": material.normal_map.image: the live page offers the built-in maps only");
    const std::string why = method_cannot_draw(s, s.raster.method);
    if (!why.empty()) throw InputError(fmt::format("{}: raster.method: the live page cannot draw {} ({})", scene.source, s.raster.method, why));
    return s;
}

Environment live_environment(const Scene& scene, const LiveOptions& o) {
    const Environment env = Environment::load(live_scene(scene, o));
    return Environment(rgbe_round_trip(env.cube(o.environment_progress)), env.rotation_deg());
}

namespace {

// Every grid point's scene must be one the renderers accept: the grids' values are refused by
// name, before any reference renders.
void check_grid_scenes(const Scene& scene, const LiveOptions& o) {
    if (!scene.environment.finite()) return;
    for (double d : o.distance_grid) {
        Scene s = scene;
        s.environment.distance = d * scene.environment.distance;
        try {
            validate_scene(s);
        } catch (const InputError& e) {
            throw InputError(fmt::format("--distance-grid: {} (distance {}): {}", d, s.environment.distance, e.what()));
        }
    }
    for (double x : o.offset_grid) {
        const Scene s = live_offset_scene(scene, x);
        try {
            validate_scene(s);
            SceneAssets::load_meshes(s);  // checks the moved mesh against the others and the scene
        } catch (const InputError& e) {
            throw InputError(fmt::format("--offset-grid: {}: {}", x, e.what()));
        }
    }
}

// The editor's starting text: the scene's raster.shader (--shader's file when given), else the
// shipped example.
nlohmann::json editor_json(const Scene& scene) {
    const std::optional<UserShader> user = load_user_shader(scene);
    if (!user) return {{"name", "assets/shaders/fresnel.glsl"}, {"text", std::string(page_file("fresnel.glsl"))}};
    return {{"name", std::filesystem::path(user->path).filename().string()}, {"text", user->text}};
}

}  // namespace

LivePageSummary write_live_page(const Scene& scene, const LiveOptions& options, const std::string& dir) {
    validate_live_options(options);
    const std::string path = (std::filesystem::path(dir) / "live.html").string();
    check_output_path(path);
    LiveOptions o = options;
    if (std::find(o.ior_grid.begin(), o.ior_grid.end(), scene.material().ior) == o.ior_grid.end() && scene.material().ior > 1.0)
        o.ior_grid.push_back(scene.material().ior);
    std::sort(o.ior_grid.begin(), o.ior_grid.end());
    Scene s = live_scene(scene, o);
    if (!o.shader.empty()) {  // --shader: the page starts in the editor's program, with that file
        s.raster.method = kUserShaderMethod;
        s.raster.shader = o.shader;
    }
    const nlohmann::json editor = editor_json(s);
    check_grid_scenes(s, o);
    const std::vector<TriangleMesh> meshes = SceneAssets::load_meshes(s);
    const auto envs = page_environments(s, o);
    const bool sphere_subject = s.objects.front().shape == ShapeKind::sphere;  // a normal map needs a sphere's UVs
    nlohmann::json data{{"size", o.size},
                        {"scene", scene_json(s, envs.front().environment.world_to_env(), meshes.empty() ? nullptr : &meshes, o.offset_grid)},
                        {"programs", page_programs(s)}, {"methods", page_methods(s)}, {"editor", editor},
                        {"normal_maps", sphere_subject ? normal_maps_json() : nlohmann::json::array()},
                        {"colormap", {{"name", "magma"}, {"lut", colormap_lut("magma")}}}};
    for (const auto& e : envs) data["environments"].push_back(environment_json(e));
    nlohmann::json coverage;
    data["references"] = references_json(s, o, envs, coverage);
    data["coverage"] = coverage;
    std::string html(page_file("live.html"));
    html = replace_all(html, "@STYLE@", std::string(page_file("live.css")));
    html = replace_all(html, "@PAGE_DATA@", std::string(page_script("page_data.js")));
    html = replace_all(html, "@SCRIPT@", std::string(page_file("live.js")));
    html = replace_all(html, "@DATA@", script_safe(data.dump()));
    write_text_file(path, html);
    return {html.size(), static_cast<int>(data["references"].size()), static_cast<int>(envs.size())};
}

}  // namespace glassbench
