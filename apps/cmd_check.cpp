// `glassbench check --bounds B.json REF TEST` (or `--dir DIR`): compares each pair and gates on the
// bounds file; the exit code is the worst verdict (0 pass, 2 warn, 1 fail; 4 bad input).
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "command_list.h"
#include "commands.h"
#include "compare_options.h"
#include "diagnostics.h"
#include "glassbench/core/atomic_file.h"
#include "glassbench/compare/bounds.h"
#include "glassbench/compare/comparison.h"
#include "glassbench/core/error.h"

namespace glassbench::app {

namespace {

struct CheckArgs {
    std::string bounds, dir, json;
    std::vector<std::string> images;  // REF TEST
    CompareCli common;
};

// Thrown after the report so that main prints one diagnostic line and returns the verdict's code.
class CheckVerdict : public Error {
public:
    explicit CheckVerdict(Verdict v)
        : Error(v == Verdict::fail ? "check FAIL: a fail bound was crossed"
                                   : "check WARN: a warn bound was crossed (a warning is not a pass)",
                exit_code(v)) {}
};

void run_check(const CheckArgs& a) {
    if (a.dir.empty() == a.images.empty()) throw InputError("check: give either REF TEST or --dir DIR");
    if (!a.json.empty()) check_output_path(a.json);
    std::vector<std::string> inputs = a.images;
    inputs.insert(inputs.end(), {a.bounds, a.common.mask});
    check_outputs_are_not_inputs({a.json}, inputs);
    const Bounds bounds = load_bounds(a.bounds);
    const auto pairs = a.dir.empty() ? std::vector{std::pair{a.images[0], a.images[1]}} : pairs_in_directory(a.dir);
    // Every pair is compared before anything is printed: bad input anywhere means no report at all.
    std::vector<CheckResult> results;
    for (const auto& [ref, test] : pairs)
        results.push_back(check_bounds(bounds, compare_files(ref, test, compare_options(a.common))));
    Verdict overall = Verdict::pass;
    for (const auto& r : results) overall = worst(overall, r.verdict);
    if (!a.json.empty()) write_text_file(a.json, check_json(results, bounds).dump(2) + "\n");
    std::FILE* out = result_stream({a.json});
    for (const auto& r : results) fmt::print(out, "{}", check_report(r));
    if (results.size() > 1) fmt::print(out, "check: {} pairs => {}\n", results.size(), verdict_name(overall));
    std::fflush(out);
    if (overall != Verdict::pass) throw CheckVerdict(overall);
}

}  // namespace

void add_check_command(CLI::App& root) {
    auto a = std::make_shared<CheckArgs>();
    CLI::App* cmd = root.add_subcommand("check", command_description("check"));
    cmd->add_option("--bounds", a->bounds, "Bounds file (JSON, see docs/compare.md)")->required();
    cmd->add_option("IMAGES", a->images, "REF TEST")->expected(2);
    cmd->add_option("--dir", a->dir, "Check every DIR/reference/NAME against DIR/test/NAME");
    cmd->add_option("--json", a->json, "Write every value and verdict as JSON (- for stdout)");
    add_compare_options(cmd, a->common);
    cmd->callback([a] { run_check(*a); });
}

}  // namespace glassbench::app
