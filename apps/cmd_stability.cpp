// `glassbench stability`: where each raster method breaks, over the IOR (bubbles included), grazing
// views, the tessellation, the environment's distance, the glass moved off its centre, a chrome
// neighbour and a non-convex shape; failure maps and a summary table.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app_common.h"
#include "command_list.h"
#include "commands.h"
#include "diagnostics.h"
#include "scene_options.h"
#include "compare_options.h"
#include "glassbench/experiments/stability.h"

namespace glassbench::app {

namespace {

struct StabilityCliOptions {
    SceneCli scene;
    StabilityOptions stability;
};

void run_stability_command(StabilityCliOptions o) {
    // --size sets the scene's camera like every command's; without it the sweep's default size stays.
    if (!o.scene.size.empty()) o.stability.size = 0;
    const auto doc = run_in_out_dir(o.scene, o.stability, "stability",
                                    [](const Scene& s, const StabilityOptions& st) { return run_stability(s, st); });
    fmt::print("{}", stability_table(doc));
    fmt::print("{}/stability.json\n", o.stability.out_dir);
}

}  // namespace

void add_stability_command(CLI::App& root) {
    auto o = std::make_shared<StabilityCliOptions>();
    auto& s = o->stability;
    CLI::App* cmd = root.add_subcommand("stability", command_description("stability"));
    add_scene_options(cmd, o->scene, "Scene file (JSON); a glass sphere");
    cmd->add_option("-o,--output", s.out_dir, "Output directory (created if missing)")->required();
    cmd->add_option("--method", s.methods, "Raster methods (default: all but background, and shader only when the scene names raster.shader)")->delimiter(',');
    cmd->add_option("--ior", s.iors, "material.ior values (default 0.5 ... 3)")->delimiter(',');
    cmd->add_option("--segments", s.segments, "Mesh tessellations, segments (rings = segments / 2)")->delimiter(',');
    cmd->add_flag("!--no-grazing", s.grazing, "Leave out the rim views");
    cmd->add_option("--distance", s.distances, "Environment distances in sphere radii, each > 1 (the parallax axis)")->delimiter(',');
    cmd->add_option("--offset", s.offsets, "Moves of the glass and camera off the environment's centre, sphere radii (the moved-object axis)")
        ->delimiter(',');
    cmd->add_option("--offset-distance", s.offset_distance, "Environment distance of the offset axis, sphere radii")
        ->capture_default_str()
        ->check(finite_number());
    cmd->add_option("--gap", s.gaps, "Gaps to a chrome neighbour sphere, sphere radii (the inter-object axis)")->delimiter(',');
    cmd->add_flag("!--no-shapes", s.shapes, "Leave out the torus and trefoil (the self-reflection axis)");
    cmd->add_option("--spp,--truth-spp", s.truth_spp, "Reference samples per pixel (a perfect square)")->capture_default_str();
    cmd->add_option("--threshold", s.error_threshold, "Object mean |error| above which a point fails")
        ->capture_default_str()
        ->check(finite_number());
    cmd->callback([o] { run_stability_command(*o); });
}

}  // namespace glassbench::app
