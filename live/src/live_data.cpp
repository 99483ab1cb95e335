#include "live_data.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "glassbench/core/error.h"
#include "glassbench/scene/glass.h"
#include "glassbench/core/rgbe.h"
#include "glassbench/core/image.h"
#include "glassbench/core/oiio_module.h"
#include "glassbench/scene/normal_map.h"
#include "glassbench/raster/raster.h"
#include "glassbench/raytrace/reference.h"
#include "glassbench/scene/assets.h"
#include "glassbench/scene/provenance.h"
#include "glassbench/scene/validate.h"

namespace glassbench::live_detail {

namespace {

std::string base64(const std::vector<std::uint8_t>& bytes) { return base64_encode(bytes.data(), bytes.size()); }

Image face_image(const CubeMap& cube, int face) {
    Image img(cube.size(), cube.size(), {"R", "G", "B"});
    img.pixels.assign(cube.face_data(face).begin(), cube.face_data(face).end());
    return img;
}

Scene reference_scene(const Scene& scene, const std::string& material, double ior, const glm::dvec3& offsets) {
    Scene s = scene;
    s.material().normal_map = NormalMapSettings{};
    s.material().kind = material == "mirror" ? MaterialKind::mirror : MaterialKind::glass;
    s.material().ior = ior;
    s.material().dispersion.reset();
    if (material == "dispersion") s.material().dispersion = glm::dvec3(ior) + offsets;
    return s;
}

std::string coverage_bytes(const Image& image) {
    const int c = image.channel_index("coverage");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(image.width) * image.height);
    for (std::size_t p = 0; p < bytes.size(); ++p)
        bytes[p] = static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(image.pixels[p * image.num_channels() + c], 0.0f, 1.0f)));
    return base64(bytes);
}

}  // namespace

std::vector<NamedEnvironment> page_environments(const Scene& scene, const LiveOptions& options) {
    std::vector<NamedEnvironment> envs;
    const std::string own = scene.environment.kind == EnvironmentKind::equirect
                                ? std::filesystem::path(scene.environment.equirect).stem().string()
                                : "scene";
    envs.push_back({own, live_environment(scene, options)});
    for (const auto& path : options.environments) {
        const std::string name = std::filesystem::path(path).stem().string();
        if (std::any_of(envs.begin(), envs.end(), [&](const NamedEnvironment& e) { return e.name == name; })) continue;
        Scene s = scene;
        s.environment = EnvironmentSettings{};
        s.environment.kind = EnvironmentKind::equirect;
        s.environment.equirect = std::filesystem::absolute(path).string();
        s.environment.rotation_deg = scene.environment.rotation_deg;
        envs.push_back({name, live_environment(s, options)});
    }
    return envs;
}

nlohmann::json page_methods(const Scene& scene) {
    nlohmann::json methods = nlohmann::json::array();
    for (const auto& method : raster_method_names()) {
        if (method == "background") continue;
        const std::string why = method_cannot_draw(scene, method);
        methods.push_back({{"name", method}, {"available", why.empty()}, {"why", why}});
    }
    return methods;
}

namespace {

// The user's text in the page's shader programs until the editor replaces it: a user_shade() that
// passes check_user_shade_defined and the marker the page looks for.
constexpr const char* kUserPlaceholder = "vec3 user_shade(Surface s) { return vec3(0.0); } // @USER_SHADER@\n";

// Index of `text` in `texts`, appended if new.
std::size_t text_index(nlohmann::json& texts, const std::string& text) {
    for (std::size_t i = 0; i < texts.size(); ++i)
        if (texts[i].get_ref<const std::string&>() == text) return i;
    texts.push_back(text);
    return texts.size() - 1;
}

}  // namespace

nlohmann::json page_programs(const Scene& scene) {
    nlohmann::json programs{{"texts", nlohmann::json::array()}, {"placeholder", kUserPlaceholder}};
    nlohmann::json& texts = programs["texts"];
    const UserShader placeholder{"<editor>", kUserPlaceholder};
    Scene s = scene;
    s.material().dispersion.reset();  // sphere-exact follows the glass references: one index
    s.material().normal_map = NormalMapSettings{};
    s.raster.method = "background";
    const ShaderProgramSource bg = raster_program_source_es300(s);
    programs["background"] = {{"vertex", bg.vertex}, {"fragment", bg.fragment}};
    for (const auto& method : raster_method_names()) {
        if (method == "background" || !method_cannot_draw(scene, method).empty()) continue;
        s.raster.method = method;
        nlohmann::json& p = programs[method];
        for (std::size_t k = 0; k < s.objects.size(); ++k) {
            const ShaderProgramSource src = raster_program_source_es300(s, &placeholder, k);
            p["vertex"] = text_index(texts, src.vertex);
            p["objects"].push_back(text_index(texts, src.fragment));
        }
        if (method == kTwoSidedMethod)  // the pass before each glass object's front pass
            for (std::size_t k = 0; k < s.objects.size(); ++k) {
                const ShaderProgramSource src = raster_back_face_source_es300(s, k);
                p["back_faces"]["vertex"] = text_index(texts, src.vertex);
                p["back_faces"]["objects"].push_back(text_index(texts, src.fragment));
            }
        if (method == kDynamicCubeMethod) p["first_level"] = kDynamicCubeFirstLevelMethod;  // the cubes' level-1 programs
        if (s.objects.front().shape != ShapeKind::sphere) continue;  // a normal map needs a sphere's UVs
        Scene mapped = s;
        mapped.material().normal_map.builtin = NormalMap::builtin_names().front();
        p["normal_map"] = text_index(texts, raster_program_source_es300(mapped, &placeholder, 0).fragment);
    }
    return programs;
}

nlohmann::json environment_json(const NamedEnvironment& env) {
    const CubeMap& cube = env.environment.cube();
    std::vector<std::uint8_t> bytes;
    for (int f = 0; f < 6; ++f) {
        const RgbeImage face = encode_rgbe(face_image(cube, f), cube.size());
        bytes.insert(bytes.end(), face.bytes.begin(), face.bytes.end());
    }
    return {{"name", env.name}, {"size", cube.size()}, {"rgbe", base64(bytes)}};
}

nlohmann::json normal_maps_json() {
    nlohmann::json maps = nlohmann::json::array();
    for (const auto& name : NormalMap::builtin_names()) {
        // Half the raster's default resolution, 8 bits per component: enough for a 256-pixel page.
        const NormalMap map = NormalMap::builtin(name, 512, 256);
        std::vector<std::uint8_t> bytes(map.data().size());
        for (std::size_t i = 0; i < bytes.size(); ++i)
            bytes[i] = static_cast<std::uint8_t>(std::lround(127.5f * (std::clamp(map.data()[i], -1.0f, 1.0f) + 1.0f)));
        maps.push_back({{"name", name}, {"width", map.width()}, {"height", map.height()}, {"xyz8", base64(bytes)}});
    }
    return maps;
}

glm::dvec3 dispersion_offsets(const Scene& scene) {
    if (scene.material().dispersion) return *scene.material().dispersion - glm::dvec3(scene.material().ior);
    const glm::dvec3 bk7 = sellmeier_indices("BK7", scene.material().wavelengths_nm);
    return bk7 - glm::dvec3(bk7.g);
}

std::vector<ReferencePoint> reference_points(const Scene& scene, const LiveOptions& options) {
    const double ior = scene.material().ior, distance = scene.environment.distance;
    std::vector<ReferencePoint> points{{"mirror", ior, distance, 0.0}};
    for (double i : options.ior_grid) {
        points.push_back({"glass", i, distance, 0.0});
        points.push_back({"dispersion", i, distance, 0.0});
    }
    if (!scene.environment.finite()) return points;
    for (double multiple : options.distance_grid)
        if (multiple != 1.0)
            for (const char* material : {"mirror", "glass"}) points.push_back({material, ior, multiple * distance, 0.0});
    for (double offset : options.offset_grid)
        if (offset != 0.0)
            for (const char* material : {"mirror", "glass"}) points.push_back({material, ior, distance, offset});
    return points;
}

Scene point_scene(const Scene& scene, const ReferencePoint& point) {
    Scene s = reference_scene(live_offset_scene(scene, point.offset), point.material, point.ior, dispersion_offsets(scene));
    // At the scene's own index the dispersive glass is the scene's, its indices exactly as the file
    // (or its glass's formula) gave them, so a formula still holds there.
    if (point.material == "dispersion" && point.ior == scene.material().ior && scene.material().dispersion)
        s.material().dispersion = scene.material().dispersion;
    s.environment.distance = point.distance;
    // The reference draws no raster program: the user's shader is the page's editor's alone.
    s.raster.method = "fresnel";
    s.raster.shader.clear();
    // The scene's reference.spectral wherever the spectrum can be traced: every point but a
    // dispersive glass whose indices are the page's (IOR plus offsets) rather than its formula's.
    const bool traceable = std::all_of(s.objects.begin(), s.objects.end(),
                                       [](const ObjectSettings& o) { return spectral_traceable(o.material); });
    s.reference.spectral = traceable ? scene.reference.spectral : 0;
    return s;
}

nlohmann::json references_json(const Scene& scene, const LiveOptions& options, const std::vector<NamedEnvironment>& envs,
                               nlohmann::json& coverage) {
    const std::vector<ReferencePoint> points = reference_points(scene, options);
    nlohmann::json refs = nlohmann::json::array();
    coverage = nlohmann::json::array();
    const int total = static_cast<int>(envs.size() * points.size());
    for (const auto& point : points) {
        const Scene s = point_scene(scene, point);
        const std::vector<TriangleMesh> meshes = SceneAssets::load_meshes(s);
        for (const auto& env : envs) {
            const RenderAssets assets(env.environment, nullptr, meshes.empty() ? nullptr : &meshes);
            const Image image = ReferenceRenderer(s, assets).render().image;
            if (std::none_of(coverage.begin(), coverage.end(), [&](const nlohmann::json& c) { return c["offset"] == point.offset; }))
                coverage.push_back({{"offset", point.offset}, {"bytes", coverage_bytes(image)}});
            refs.push_back({{"env", env.name}, {"material", point.material}, {"ior", point.material == "mirror" ? 0.0 : point.ior},
                            {"distance", scene.environment.finite() ? point.distance : 0.0}, {"offset", point.offset},
                            {"spectral", s.reference.spectral}, {"label", reference_kind_label(s.reference.spectral)},
                            {"rgbe", base64(encode_rgbe(image, options.size).bytes)}});
            if (options.progress) options.progress(static_cast<int>(refs.size()), total);
        }
    }
    return refs;
}

std::string colormap_lut(const std::string& name) {
    float ramp[256], rgb[3 * 256];
    for (int i = 0; i < 256; ++i) ramp[i] = i / 255.0f;
    oiio_module::functions().colour_map(ramp, 256, name, rgb);
    std::vector<std::uint8_t> bytes(256 * 3);
    for (int i = 0; i < 256 * 3; ++i)
        // OIIO's maps are linear: encode to sRGB for the page, as the PNG heatmaps are.
        bytes[i] = static_cast<std::uint8_t>(std::lround(255.0f * linear_to_srgb(std::clamp(rgb[i], 0.0f, 1.0f))));
    return base64(bytes);
}

}  // namespace glassbench::live_detail
