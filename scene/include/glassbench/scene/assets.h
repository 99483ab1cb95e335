// The files a scene names, loaded once by the caller and handed to both renderers: its environment,
// its first object's normal map, its mesh objects' triangles and the user's raster shader. A sweep keeps them across its
// points (experiments/), so no renderer reads a file itself. Depends on environment.h,
// normal_map.h, triangle_mesh.h, user_shader.h.
#pragma once

#include <optional>

#include "glassbench/scene/environment.h"
#include "glassbench/scene/normal_map.h"
#include "glassbench/scene/triangle_mesh.h"
#include "glassbench/scene/user_shader.h"

#include <vector>

namespace glassbench {

struct Scene;

// What a renderer reads besides the scene: views of assets the caller keeps alive for the
// renderer's lifetime. An environment alone converts to it, for a scene without a normal map.
struct RenderAssets {
    RenderAssets(const Environment& environment, const NormalMap* normal_map = nullptr,  // implicit on purpose
                 const std::vector<TriangleMesh>* meshes = nullptr, const UserShader* user_shader = nullptr)
        : environment(environment), normal_map(normal_map), meshes(meshes), user_shader(user_shader) {}
    const Environment& environment;
    const NormalMap* normal_map;               // the first object's normal map; null when it has none
    const std::vector<TriangleMesh>* meshes;   // object i's placed mesh at [i] (empty for a sphere); null
                                               // when the scene has no mesh object
    const UserShader* user_shader;             // raster.shader's file; null when the scene names none
};

// The assets of one scene, owned.
struct SceneAssets {
    Environment environment;
    std::optional<NormalMap> normal_map;  // present when the first object's material names one
    std::vector<TriangleMesh> meshes;     // per object (load_object_mesh), empty for a sphere; none at
                                          // all when the scene has no mesh object
    std::optional<UserShader> user_shader;  // present when raster.shader names a file (load_user_shader)

    // Loads the scene's user shader (load_user_shader), environment (Environment::load), normal map
    // (load_normal_map) and meshes (load_object_mesh, then check_scene_geometry); throws InputError
    // naming the file.
    static SceneAssets load(const Scene& scene);
    // The meshes alone (empty when the scene has none), checked against each other and the scene.
    static std::vector<TriangleMesh> load_meshes(const Scene& scene);
    operator RenderAssets() const {
        return {environment, normal_map ? &*normal_map : nullptr, meshes.empty() ? nullptr : &meshes,
                user_shader ? &*user_shader : nullptr};
    }
};

// True when some object of the scene is a mesh.
bool has_mesh_objects(const Scene& scene);

// Throws Error when `assets` hold no normal map and the scene's material names one, or hold one it
// does not name, or hold no mesh for a mesh object: a caller's mistake, which would otherwise render
// another scene than the file's; and when the scene's method is "shader" and they hold no shader.
void check_render_assets(const Scene& scene, const RenderAssets& assets);

}  // namespace glassbench
