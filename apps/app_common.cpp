#include "app_common.h"
#include "progress.h"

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
    for (const EnvironmentNote& n : environment_notes(scene, env)) note_once(n.file, n.message);
    return env;
}

CubeProgress environment_bar() { return progress_bar("environment"); }

void build_cube_shown(const Environment& env) { env.cube(environment_bar()); }

EvaluationProgress evaluation_progress(const std::string& label) {
    EvaluationProgress progress;
    progress.environment = environment_bar;
    if (auto bar = progress_bar(label))
        progress.points = [bar = std::move(bar)](std::size_t done, std::size_t total, const std::string&) mutable {
            bar(static_cast<int>(done), static_cast<int>(total));
        };
    return progress;
}

SceneAssets load_assets_noted(const Scene& scene) {
    std::optional<UserShader> shader = load_user_shader(scene);  // a bad shader or mesh fails before the environment loads
    std::vector<TriangleMesh> meshes = SceneAssets::load_meshes(scene);
    return SceneAssets{load_environment_noted(scene), load_normal_map(scene), std::move(meshes), std::move(shader)};
}

}  // namespace glassbench::app
