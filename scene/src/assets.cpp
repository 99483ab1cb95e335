#include "glassbench/scene/assets.h"

#include "glassbench/core/error.h"
#include "glassbench/scene/mesh_file.h"
#include "glassbench/scene/scene.h"
#include "glassbench/scene/validate.h"

#include <algorithm>

namespace glassbench {

bool has_mesh_objects(const Scene& scene) {
    return std::any_of(scene.objects.begin(), scene.objects.end(), [](const ObjectSettings& o) { return o.shape == ShapeKind::mesh; });
}

std::vector<TriangleMesh> SceneAssets::load_meshes(const Scene& scene) {
    if (!has_mesh_objects(scene)) return {};
    std::vector<TriangleMesh> meshes(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (scene.objects[i].shape == ShapeKind::mesh) meshes[i] = load_object_mesh(scene, i);
    check_scene_geometry(scene, meshes);
    return meshes;
}

SceneAssets SceneAssets::load(const Scene& scene) {
    std::optional<UserShader> shader = load_user_shader(scene);  // the cheaper checks fail before the environment loads
    std::vector<TriangleMesh> meshes = load_meshes(scene);
    return SceneAssets{Environment::load(scene), load_normal_map(scene), std::move(meshes), std::move(shader)};
}

void check_render_assets(const Scene& scene, const RenderAssets& assets) {
    const bool named = scene.material().normal_map.enabled();
    if (named && !assets.normal_map)
        throw Error(scene.source + ": material.normal_map: the renderer was given no normal map (load it with SceneAssets::load)");
    if (!named && assets.normal_map)
        throw Error(scene.source + ": material.normal_map: the renderer was given a normal map the material does not name");
    if (has_mesh_objects(scene) && (!assets.meshes || assets.meshes->size() != scene.objects.size()))
        throw Error(scene.source + ": objects: the renderer was given no meshes for the mesh objects (load them with SceneAssets::load)");
    if (scene.raster.method == kUserShaderMethod && !assets.user_shader)
        throw Error(scene.source + ": raster.shader: the renderer was given no user shader (load it with SceneAssets::load)");
}

}  // namespace glassbench
