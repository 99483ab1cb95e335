#include "scene_options.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "diagnostics.h"
#include "glassbench/scene/scene_file.h"

namespace glassbench::app {

void add_scene_options(CLI::App* cmd, SceneCli& o, const std::string& help, bool with_size) {
    cmd->add_option("--scene", o.scene, help + "; - reads it from stdin (relative paths then against the working directory)")
        ->required();
    if (with_size) cmd->add_option("--size", o.size, "Image size WIDTHxHEIGHT or N (N x N), replacing the scene camera's");
    cmd->add_option("--set", o.sets, "Set a scene field, PATH=VALUE (material.ior=1.6, camera.eye=[0,0,5]); repeatable")
        ->type_name("PATH=VALUE")
        ->allow_extra_args(false);  // one PATH=VALUE per --set, so no positional argument is taken
}

void add_spp_option(CLI::App* cmd, SceneCli& o) {
    cmd->add_option("--spp", o.spp, "Reference samples per pixel, a perfect square n*n (the scene's reference.spp)");
}

std::vector<SceneOverride> scene_overrides(const SceneCli& o) {
    std::vector<SceneOverride> overrides;
    if (!o.size.empty()) overrides = size_overrides(o.size);
    if (o.spp) overrides.push_back({"reference.spp", *o.spp, fmt::format("--spp {}", *o.spp)});
    for (const auto& text : o.sets) overrides.push_back(parse_set_override(text));
    return overrides;
}

Scene load_scene_cli(const SceneCli& o) {
    const std::vector<SceneOverride> overrides = scene_overrides(o);
    Scene scene = load_scene(o.scene, overrides);
    std::vector<std::string> set;
    for (const auto& v : overrides) set.push_back(v.path + "=" + v.value.dump());
    detail(fmt::format("scene {}: {}x{}{}", scene.source, scene.camera.width, scene.camera.height,
                       set.empty() ? std::string() : fmt::format(", overridden: {}", fmt::join(set, ", "))));
    return scene;
}

}  // namespace glassbench::app
