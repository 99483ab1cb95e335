// `glassbench live --scene SCENE -o DIR`: writes DIR/live.html, the self-contained WebGL2 page with the
// raster programs, the reference grid and a live error heatmap (docs/live.md).
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app_common.h"
#include "command_list.h"
#include "commands.h"
#include "scene_options.h"
#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/live/live.h"

namespace glassbench::app {

namespace {

struct LiveCommandOptions {
    SceneCli scene;
    std::string dir;
    LiveOptions live;
};

void run_live(LiveCommandOptions& o) {
    validate_live_options(o.live);
    // A path typed on the command line is the working directory's, as raster --shader's.
    if (!o.live.shader.empty()) o.live.shader = std::filesystem::absolute(o.live.shader).lexically_normal().string();
    check_output_directory(o.dir);
    const Scene scene = load_scene_cli(o.scene);
    CreatedDirectory dir(o.dir);  // removed again if the page cannot be made (a bad --env)
    o.live.progress = progress_bar("references");
    o.live.environment_progress = environment_bar();
    const LivePageSummary s = write_live_page(scene, o.live, o.dir);
    dir.keep();
    fmt::print("{}\n", (std::filesystem::path(o.dir) / "live.html").string());
    note(fmt::format("{} environments, {} reference images, {:.1f} MB", s.environments, s.references, s.bytes / 1e6));
}

}  // namespace

void add_live_command(CLI::App& root) {
    auto o = std::make_shared<LiveCommandOptions>();
    CLI::App* cmd = root.add_subcommand("live", command_description("live"));
    // The page is square: its own --size N replaces the scene's camera size.
    add_scene_options(cmd, o->scene, "Scene file (JSON): camera, sphere, starting program and parameters", false);
    cmd->add_option("-o,--output", o->dir, "Output directory (created if missing); the page is DIR/live.html")->required();
    cmd->add_option("--size", o->live.size, "Page image width and height, pixels [16, 1024]");
    cmd->add_option("--face-size", o->live.face_size, "Cube-map face size of the embedded environments, texels");
    cmd->add_option("--ior-grid", o->live.ior_grid, "IORs with a reference image (the scene's is added)")->delimiter(',');
    cmd->add_option("--distance-grid", o->live.distance_grid,
                    "Environment distances with references, as multiples of the scene's finite environment.distance (1 is added)")
        ->delimiter(',');
    cmd->add_option("--offset-grid", o->live.offset_grid, "Offsets of object 0 along +x with references, scene units (0 is added)")
        ->delimiter(',');
    cmd->add_option("--shader", o->live.shader, "GLSL file of vec3 user_shade(Surface s) the page's shader editor starts from "
                                                "(docs/raster.md \"Your own shader\")");
    cmd->add_option("--spp", o->live.spp, "Reference samples per pixel (a perfect square)");
    cmd->add_option("--env", o->live.environments, "Another equirect environment (EXR/HDR) to offer; repeatable");
    cmd->callback([o] { run_live(*o); });
}

}  // namespace glassbench::app
