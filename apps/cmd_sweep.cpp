// `glassbench sweep`: renders, times and compares every point of a sweep spec (or one shard of
// it), and `--merge` joins the shards' result files.
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app_common.h"
#include "command_list.h"
#include "commands.h"
#include "diagnostics.h"
#include "glassbench/core/atomic_file.h"
#include "glassbench/core/error.h"
#include "glassbench/core/json_file.h"
#include "glassbench/experiments/sweep.h"
#include "glassbench/scene/scene_overrides.h"

namespace glassbench::app {

namespace {

struct SweepCliOptions {
    std::string spec;
    std::string out_dir;
    std::string shard = "0/1";
    std::vector<std::string> merge;
    std::string size;               // --size WxH or N: every point's camera
    std::optional<int> truth_spp;   // --spp: the truth's samples per pixel (the spec's truth.spp)
    std::vector<std::string> sets;  // --set PATH=VALUE: every point's scene, before the axes
};

// The spec with the command line's overrides: --spp becomes the spec's truth.spp (checked as the
// spec's own would be), --size and --set patch every point's scene before its axes.
SweepSpec load_spec_cli(const SweepCliOptions& o) {
    std::vector<SceneOverride> overrides;
    if (!o.size.empty()) overrides = size_overrides(o.size);
    for (const auto& text : o.sets) overrides.push_back(parse_set_override(text));
    if (!o.truth_spp) return load_sweep_spec(o.spec, overrides);
    nlohmann::json document = read_json_file(o.spec);
    if (document.is_object() && (!document.contains("truth") || document["truth"].is_object()))
        document["truth"]["spp"] = *o.truth_spp;
    return parse_sweep_spec(document, o.spec, sweep_spec_dir(o.spec), overrides);
}

void run_sweep_command(const SweepCliOptions& o) {
    if (!o.merge.empty() && !o.spec.empty()) throw InputError("sweep: give either a spec or --merge shard files, not both");
    if (o.merge.empty() && o.spec.empty()) throw InputError("sweep: give a spec file (or --merge shard files)");
    if (!o.merge.empty() && (!o.sets.empty() || !o.size.empty() || o.truth_spp))
        throw InputError("sweep: --set, --size and --spp change a spec's points; --merge joins finished shards and takes none");
    check_output_directory(o.out_dir);
    if (!o.merge.empty()) {
        CreatedDirectory dir(o.out_dir);  // removed again if the shards cannot be merged
        const auto merged = merge_sweep_results(o.merge, o.out_dir);
        dir.keep();
        fmt::print("{}/results.json ({} points)\n", o.out_dir, merged["rows"].size());
        return;
    }
    SweepOptions options;
    options.out_dir = o.out_dir;
    if (o.shard == "auto") shard_from_environment([](const char* name) { return std::getenv(name); }, options.shard, options.shards);
    else parse_shard(o.shard, options.shard, options.shards);
    options.note = note_once;
    const SweepSpec spec = load_spec_cli(o);
    if (!spec.skipped.empty())
        note(fmt::format("{}: {} point(s) left out, their method cannot draw their scene (first: point {}, {}); results.json lists them under spec.skipped",
                         o.spec, spec.skipped.size(), spec.skipped.front().index, spec.skipped.front().why));
    options.progress = evaluation_progress("sweep");
    CreatedDirectory dir(o.out_dir);  // removed again if the sweep fails
    const auto results = run_sweep(spec, options);
    dir.keep();
    const std::string stem = options.shards == 1 ? "results" : fmt::format("results.shard-{}-of-{}", options.shard, options.shards);
    fmt::print("{}/{}.json ({} points)\n", o.out_dir, stem, results["rows"].size());
}

}  // namespace

void add_sweep_command(CLI::App& root) {
    auto o = std::make_shared<SweepCliOptions>();
    CLI::App* cmd = root.add_subcommand("sweep", command_description("sweep"));
    cmd->add_option("spec", o->spec, "Sweep spec (JSON), see docs/experiments.md");
    cmd->add_option("-o,--output", o->out_dir, "Output directory (created if missing)")->required();
    cmd->add_option("--shard", o->shard, "Run shard i of N (i/N, 0-based): the points with index % N == i; auto: i and N from a Slurm array task "
                   "or GLASSBENCH_SHARD_INDEX/GLASSBENCH_SHARD_COUNT (docs/experiments.md)");
    cmd->add_option("--merge", o->merge, "Join these shard result files into OUTPUT/results.json");
    cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT or N (N x N) of every point, replacing the spec scene's");
    cmd->add_option("--spp,--truth-spp", o->truth_spp, "The truth's samples per pixel, a perfect square (the spec's truth.spp)");
    cmd->add_option("--set", o->sets, "Set a scene field of every point, PATH=VALUE (material.ior=1.6), before the axes; repeatable")
        ->type_name("PATH=VALUE")
        ->allow_extra_args(false);
    cmd->callback([o] { run_sweep_command(*o); });
}

}  // namespace glassbench::app
