// The files a scene names, loaded once by the caller and handed to both renderers: its environment
// and its material's normal map. A sweep keeps them across its points (experiments/), so no
// renderer reads a file itself. Depends on environment.h, normal_map.h.
#pragma once

#include <optional>

#include "glassbench/scene/environment.h"
#include "glassbench/scene/normal_map.h"

namespace glassbench {

struct Scene;

// What a renderer reads besides the scene: views of assets the caller keeps alive for the
// renderer's lifetime. An environment alone converts to it, for a scene without a normal map.
struct RenderAssets {
    RenderAssets(const Environment& environment, const NormalMap* normal_map = nullptr)  // implicit on purpose
        : environment(environment), normal_map(normal_map) {}
    const Environment& environment;
    const NormalMap* normal_map;  // the material's normal map; null when it has none
};

// The assets of one scene, owned.
struct SceneAssets {
    Environment environment;
    std::optional<NormalMap> normal_map;  // present when the material names one

    // Loads the scene's environment (Environment::load) and normal map (load_normal_map); throws
    // InputError naming the file.
    static SceneAssets load(const Scene& scene);
    operator RenderAssets() const { return {environment, normal_map ? &*normal_map : nullptr}; }
};

// Throws Error when `assets` hold no normal map and the scene's material names one, or hold one it
// does not name: a caller's mistake, which would otherwise render another scene than the file's.
void check_render_assets(const Scene& scene, const RenderAssets& assets);

}  // namespace glassbench
