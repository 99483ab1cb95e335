#include "app_common.h"

#include <cstdio>

#include <fmt/format.h>

#include "glassbench/core/error.h"

namespace glassbench::app {

void note(const std::string& text) { fmt::print(stderr, "glassbench: note: {}\n", text); }

void require_finite(const Image& image, const std::string& what) {
    const std::size_t bad = count_nonfinite(image);
    if (bad > 0)
        throw Error(fmt::format("{}: the rendered image holds {} non-finite value(s) (NaN or infinity); nothing was written", what, bad));
}

Environment load_environment_noted(const Scene& scene) {
    Environment env = Environment::load(scene);
    const auto& r = env.report();
    if (r.clamped_negative > 0)
        note(fmt::format("environment: {} negative texel value(s) (down to {}) clamped to 0", r.clamped_negative, r.min_value));
    if (r.equirect_width > 0 && r.equirect_width != 2 * r.equirect_height)
        note(fmt::format("environment: {} is {}x{}, not 2:1; it is stretched over the whole sphere as a lat-long map",
                         scene.environment.equirect, r.equirect_width, r.equirect_height));
    return env;
}

SceneAssets load_assets_noted(const Scene& scene) {
    std::vector<TriangleMesh> meshes = SceneAssets::load_meshes(scene);  // a bad mesh fails before the environment loads
    return SceneAssets{load_environment_noted(scene), load_normal_map(scene), std::move(meshes)};
}

}  // namespace glassbench::app
