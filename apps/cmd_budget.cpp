// `glassbench budget`: the error budget of a scene, from the seed's fresnel program to the exact
// sphere, one rung per piece of physics, each step's share of the total error.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app_common.h"
#include "command_list.h"
#include "commands.h"
#include "diagnostics.h"
#include "scene_options.h"
#include "glassbench/experiments/budget.h"

namespace glassbench::app {

namespace {

struct BudgetCliOptions {
    SceneCli scene;
    BudgetOptions budget;
};

void run_budget_command(const BudgetCliOptions& o) {
    const auto budget = run_in_out_dir(o.scene, o.budget, "budget", [](const Scene& s, const BudgetOptions& b) { return run_budget(s, b); });
    fmt::print("{:<40} {:>12} {:>10}\n", "step", "error", "share %");
    for (const auto& step : budget["steps"])
        fmt::print("{:<40} {:>12.5g} {:>10}\n", step["step"].get<std::string>(), step["error"].get<double>(),
                   step["share_percent"].is_null() ? std::string("-") : fmt::format("{:.1f}", step["share_percent"].get<double>()));
    fmt::print("{:<40} {:>12.5g} {:>10.1f}\n", "residual", budget["residual"]["error"].get<double>(),
               budget["residual"]["share_percent"].get<double>());
    fmt::print("{}/budget.json\n", o.budget.out_dir);
}

}  // namespace

void add_budget_command(CLI::App& root) {
    auto o = std::make_shared<BudgetCliOptions>();
    CLI::App* cmd = root.add_subcommand("budget", command_description("budget"));
    add_scene_options(cmd, o->scene, "Scene file (JSON); a glass sphere");
    cmd->add_option("-o,--output", o->budget.out_dir, "Output directory (created if missing)")->required();
    cmd->add_option("--bounces", o->budget.bounces, "Internal bounces of the sphere-exact rung, [1, 16]")->capture_default_str();
    cmd->add_option("--spp,--truth-spp", o->budget.truth_spp, "Reference samples per pixel (a perfect square)")->capture_default_str();
    cmd->add_option("--spectral", o->budget.spectral,
                    "Wavelengths of the spectral truth of the three-wavelengths rung (a glass with a formula), 0 = none")
        ->capture_default_str();
    cmd->add_option("--frames", o->budget.raster_frames, "Timed frames per rung (median)")->capture_default_str()->check(CLI::Range(1, 1000));
    cmd->callback([o] { run_budget_command(*o); });
}

}  // namespace glassbench::app
