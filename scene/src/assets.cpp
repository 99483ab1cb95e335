#include "glassbench/scene/assets.h"

#include "glassbench/core/error.h"
#include "glassbench/scene/scene.h"

namespace glassbench {

SceneAssets SceneAssets::load(const Scene& scene) { return SceneAssets{Environment::load(scene), load_normal_map(scene)}; }

void check_render_assets(const Scene& scene, const RenderAssets& assets) {
    const bool named = scene.material.normal_map.enabled();
    if (named && !assets.normal_map)
        throw Error(scene.source + ": material.normal_map: the renderer was given no normal map (load it with SceneAssets::load)");
    if (!named && assets.normal_map)
        throw Error(scene.source + ": material.normal_map: the renderer was given a normal map the material does not name");
}

}  // namespace glassbench
