// `glassbench fit`: the empirical Fresnel's bias, scale and power that minimise the seed's fresnel
// method's error against the reference, per IOR, beside the seed's defaults and Schlick's choice.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app_common.h"
#include "command_list.h"
#include "commands.h"
#include "diagnostics.h"
#include "scene_options.h"
#include "glassbench/experiments/fit.h"

namespace glassbench::app {

namespace {

struct FitCliOptions {
    SceneCli scene;
    FitOptions fit;
};

void run_fit_command(const FitCliOptions& o) {
    const auto fit = run_in_out_dir(o.scene, o.fit, "fit", [](const Scene& s, const FitOptions& f) { return run_fit(s, f); });
    fmt::print("| IOR | seed error | Schlick error | fitted error | bias | scale | power |\n|---|---|---|---|---|---|---|\n");
    for (const auto& row : fit["fits"]) {
        const auto& p = row["fit"]["params"];
        fmt::print("| {} | {:.4g} | {:.4g} | {:.4g} | {:.3f} | {:.3f} | {:.2f} |\n", row["ior"].get<double>(),
                   row["seed"]["error"].get<double>(), row["schlick"]["error"].get<double>(), row["fit"]["error"].get<double>(),
                   p["bias"].get<double>(), p["scale"].get<double>(), p["power"].get<double>());
    }
    fmt::print("{}/fit.json\n", o.fit.out_dir);
}

}  // namespace

void add_fit_command(CLI::App& root) {
    auto o = std::make_shared<FitCliOptions>();
    CLI::App* cmd = root.add_subcommand("fit", command_description("fit"));
    add_scene_options(cmd, o->scene, "Scene file (JSON); a glass sphere");
    cmd->add_option("-o,--output", o->fit.out_dir, "Output directory (created if missing)")->required();
    cmd->add_option("--ior", o->fit.iors, "Indices of refraction to fit (default 1.1 ... 2.4)")->delimiter(',');
    cmd->add_option("--spp,--truth-spp", o->fit.truth_spp, "Reference samples per pixel (a perfect square)")->capture_default_str();
    cmd->add_option("--evaluations", o->fit.max_evaluations, "Frames rendered per IOR by Nelder-Mead")->capture_default_str();
    cmd->callback([o] { run_fit_command(*o); });
}

}  // namespace glassbench::app
