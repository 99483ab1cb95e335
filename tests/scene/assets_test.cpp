// SceneAssets: what a scene names is loaded once, and a renderer's assets must be the scene's.
#include <gtest/gtest.h>

#include "glassbench/core/error.h"
#include "glassbench/scene/assets.h"
#include "glassbench/scene/scene.h"

namespace glassbench {
namespace {

Scene small_scene() {
    Scene s;
    s.source = "<assets>";
    s.environment.face_size = 8;
    return s;
}

TEST(SceneAssets, LoadsTheNormalMapExactlyWhenTheMaterialNamesOne) {
    Scene s = small_scene();
    EXPECT_FALSE(SceneAssets::load(s).normal_map.has_value());
    s.material().normal_map.builtin = "tiles";
    const SceneAssets assets = SceneAssets::load(s);
    ASSERT_TRUE(assets.normal_map.has_value());
    // The same texels the built-in generator gives: the assets hold the material's map, not another.
    EXPECT_EQ(assets.normal_map->data(), NormalMap::builtin("tiles").data());
    const RenderAssets view = assets;
    EXPECT_EQ(view.normal_map, &*assets.normal_map);
    EXPECT_EQ(&view.environment, &assets.environment);
}

TEST(SceneAssets, AMissingOrUnnamedNormalMapIsRefused) {
    Scene s = small_scene();
    const SceneAssets plain = SceneAssets::load(s);
    EXPECT_NO_THROW(check_render_assets(s, plain));
    const NormalMap map = NormalMap::builtin("waves", 16, 8);
    EXPECT_THROW(check_render_assets(s, RenderAssets(plain.environment, &map)), Error);
    s.material().normal_map.builtin = "waves";
    EXPECT_THROW(check_render_assets(s, plain), Error);
    EXPECT_NO_THROW(check_render_assets(s, RenderAssets(plain.environment, &map)));
}

}  // namespace
}  // namespace glassbench
