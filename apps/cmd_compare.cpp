// `glassbench compare REF TEST`: per-pixel error maps, statistics per region as a table on stdout,
// and on request JSON, CSV rows, an EXR of every map, a heatmap and a side-by-side sheet.
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands.h"
#include "compare_options.h"
#include "glassbench/atomic_file.h"
#include "glassbench/comparison.h"
#include "glassbench/error.h"
#include "glassbench/report.h"

namespace glassbench::app {

namespace {

struct CompareArgs {
    std::string reference, test;
    std::string out_dir, json, csv, maps;
    std::string metric = "flip";
    CompareCli common;
};

// -o DIR fills in every output not given explicitly.
void apply_out_dir(CompareArgs& a) {
    if (a.out_dir.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(a.out_dir, ec);
    if (ec) throw OutputError(a.out_dir + ": cannot create directory: " + ec.message());
    if (a.json.empty()) a.json = a.out_dir + "/compare.json";
    if (a.maps.empty()) a.maps = a.out_dir + "/maps.exr";
}

Image maps_image(const Comparison& c) {
    std::vector<std::string> names;
    for (const auto& m : c.maps.maps) names.push_back(m.name);
    Image img(c.maps.width, c.maps.height, names);
    for (std::size_t i = 0; i < c.maps.maps[0].values.size(); ++i)
        for (std::size_t m = 0; m < names.size(); ++m) img.pixels[i * names.size() + m] = c.maps.maps[m].values[i];
    return img;
}

void run_compare(CompareArgs a) {
    map_index(a.metric);
    apply_out_dir(a);
    for (const auto* path : {&a.json, &a.csv, &a.maps})
        if (!path->empty()) check_output_path(*path);
    const Comparison c = compare_files(a.reference, a.test, compare_options(a.common));
    if (!a.json.empty()) write_text_file(a.json, comparison_json(c).dump(2) + "\n");
    if (!a.maps.empty()) write_exr(a.maps, maps_image(c));
    if (!a.csv.empty()) append_csv(a.csv, c);
    fmt::print("{}", comparison_table(c, a.metric));
}

}  // namespace

void add_compare_command(CLI::App& root) {
    auto a = std::make_shared<CompareArgs>();
    CLI::App* cmd = root.add_subcommand("compare", "Error maps, statistics per region, heatmaps of TEST against REF");
    cmd->add_option("REF", a->reference, "Reference image (EXR, HDR, PNG, JPEG, TIFF)")->required();
    cmd->add_option("TEST", a->test, "Test image: same size and channels as REF")->required();
    cmd->add_option("-o,--out", a->out_dir, "Output directory: compare.json and maps.exr unless named otherwise");
    cmd->add_option("--json", a->json, "Write every statistic, input and option as JSON");
    cmd->add_option("--csv", a->csv, "Append one row per region to this CSV file");
    cmd->add_option("--maps", a->maps, "Write every per-pixel map as a channel of an EXR");
    cmd->add_option("--metric", a->metric, "Map for the table's distribution columns (abs, abs.Y, rel, flip, ssim, ...)");
    add_compare_options(cmd, a->common);
    cmd->callback([a] { run_compare(*a); });
}

}  // namespace glassbench::app
