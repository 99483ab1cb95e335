#include "app_common.h"

#include <cstdio>

#include <fmt/format.h>

#include "glassbench/core/error.h"
#include "glassbench/scene/scene_file.h"

namespace glassbench::app {

void require_finite(const Image& image, const std::string& what) {
    const std::size_t bad = count_nonfinite(image);
    if (bad > 0)
        throw Error(fmt::format("{}: the rendered image holds {} non-finite value(s) (NaN or infinity); nothing was written", what, bad));
}

Environment load_environment_noted(const Scene& scene) {
    Environment env = Environment::load(scene);
    const auto& r = env.report();
    const EnvironmentSettings& e = scene.environment;
    // The file the notes are about: the equirect, or the first face (faces are loaded as one set).
    const std::string& given = e.kind == EnvironmentKind::faces ? e.faces[0] : e.equirect;
    const std::string file = resolve_path(scene, given);
    if (r.clamped_negative > 0)
        note_once(file, fmt::format("environment: {}: {} negative texel value(s) (down to {}) clamped to 0", given,
                                    r.clamped_negative, r.min_value));
    if (r.equirect_width > 0 && r.equirect_width != 2 * r.equirect_height)
        note_once(file, fmt::format("environment: {} is {}x{}, not 2:1; it is stretched over the whole sphere as a lat-long map",
                                    given, r.equirect_width, r.equirect_height));
    return env;
}

SceneAssets load_assets_noted(const Scene& scene) {
    std::optional<UserShader> shader = load_user_shader(scene);  // a bad shader or mesh fails before the environment loads
    std::vector<TriangleMesh> meshes = SceneAssets::load_meshes(scene);
    return SceneAssets{load_environment_noted(scene), load_normal_map(scene), std::move(meshes), std::move(shader)};
}

}  // namespace glassbench::app
