// Helpers shared by the glassbench subcommands: loading a scene with a note on stderr about what
// environment loading did, printing diagnostics, and running an experiment into its output
// directory. Depends on the scene library and CLI11.
#pragma once

#include <functional>
#include <string>

#include "glassbench/core/atomic_file.h"
#include "glassbench/core/image.h"
#include "glassbench/experiments/sweep.h"
#include "glassbench/scene/assets.h"
#include "glassbench/scene/environment.h"
#include "glassbench/scene/scene.h"
#include "diagnostics.h"
#include "progress.h"
#include "scene_options.h"

namespace glassbench::app {

// Throws Error (exit 70: a renderer bug) if the image holds a NaN or an infinity; called on
// every rendered image before it is written, so a broken render never exits 0.
void require_finite(const Image& image, const std::string& what);

// Loads the environment of a scene and notes on stderr, once per environment file, anything it
// clamped or stretched.
Environment load_environment_noted(const Scene& scene);
// The scene's assets (SceneAssets::load) with the environment's notes.
SceneAssets load_assets_noted(const Scene& scene);
// The "environment" progress bar that follows a cube map's conversion from its source, on a
// terminal (progress_bar).
CubeProgress environment_bar();
// Builds the environment's cube map now (Environment::cube), with environment_bar(): for the
// commands that sample it, before their own phases start.
void build_cube_shown(const Environment& env);
// What an experiment shows on a terminal as it runs: environment_bar() for each cube map it
// converts, and a bar named `label` over its points.
EvaluationProgress evaluation_progress(const std::string& label);

// Runs an experiment that writes into options.out_dir, as every such command does: the directory is
// checked before the scene loads (a bad --out fails at once), created, and removed again if `run`
// throws; `options` gets the CLI's environment notes and progress bars (evaluation_progress(label)).
// Returns what run(scene, options) returns, the experiment's document.
template <class Options, class Run>
auto run_in_out_dir(const SceneCli& cli, Options options, const std::string& label, Run&& run) {
    check_output_directory(options.out_dir);
    const Scene scene = load_scene_cli(cli);
    CreatedDirectory dir(options.out_dir);
    options.note = note_once;
    options.progress = evaluation_progress(label);
    auto doc = run(scene, options);
    dir.keep();
    return doc;
}

}  // namespace glassbench::app
