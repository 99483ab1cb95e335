// The options every command that takes a scene shares: --scene FILE ("-": standard input), --size
// WxH, --spp N and --set PATH=VALUE, which patch the scene file's JSON before it is checked
// (glassbench/scene/scene_overrides.h). Depends on CLI11 and the scene library.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glassbench/scene/scene.h"
#include "glassbench/scene/scene_overrides.h"

namespace CLI {
class App;
}

namespace glassbench::app {

struct SceneCli {
    std::string scene;              // path, or "-" for standard input
    std::string size;               // --size WxH or N; empty: the scene's camera size
    std::optional<int> spp;         // --spp as reference.spp (add_spp_option)
    std::vector<std::string> sets;  // --set PATH=VALUE, in the order given
};

// Registers --scene (required) with `help`, --set and, if `with_size`, --size.
void add_scene_options(CLI::App* cmd, SceneCli& o, const std::string& help, bool with_size = true);

// Registers --spp N as the scene's reference.spp, for commands that render the scene's reference.
void add_spp_option(CLI::App* cmd, SceneCli& o);

// The overrides the options stand for: --size, then --spp, then each --set (so a --set has the
// last word on a field either names).
std::vector<SceneOverride> scene_overrides(const SceneCli& o);

// load_scene with the overrides; with --verbose, notes which file was read and what was overridden.
Scene load_scene_cli(const SceneCli& o);

}  // namespace glassbench::app
