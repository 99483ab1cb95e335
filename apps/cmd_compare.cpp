// `glassbench compare REF TEST`: per-pixel error maps, statistics per region as a table on stdout,
// and on request JSON, CSV rows, an EXR of every map, a heatmap and a side-by-side sheet.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "command_list.h"
#include "commands.h"
#include "glassbench/scene/provenance.h"
#include "compare_options.h"
#include "output_options.h"
#include "diagnostics.h"
#include "progress.h"
#include "glassbench/core/atomic_file.h"
#include "glassbench/compare/comparison.h"
#include "glassbench/core/error.h"
#include "glassbench/compare/heatmap.h"
#include "glassbench/core/image.h"
#include "glassbench/compare/report.h"

namespace glassbench::app {

namespace {

namespace fs = std::filesystem;

struct CompareArgs {
    std::string reference, test;
    std::string out_dir, json, csv, maps, heatmap, sheet;
    std::string metric = "flip", exposure = "auto";
    std::optional<std::string> tonemap;
    HeatmapCli heat;
    CompareCli common;
};

// -o DIR fills in every output not given explicitly. A missing DIR is only created once the
// comparison has succeeded, so bad input leaves no empty directory behind; until then its nearest
// existing ancestor must be a writable directory.
bool apply_out_dir(CompareArgs& a) {
    if (a.out_dir.empty()) return false;
    for (auto [path, name] : {std::pair{&a.json, "compare.json"}, {&a.maps, "maps.exr"}, {&a.heatmap, "heatmap.png"},
                              {&a.sheet, "sheet.png"}})
        if (path->empty()) *path = a.out_dir + "/" + name;
    if (fs::is_directory(a.out_dir)) return false;
    check_output_directory(a.out_dir);
    return true;
}

// One line on stderr when the inputs' footprints or environment lookups differ: the background's
// error then measures sampling or the cube map's resampling, not the method (docs/compare.md).
void warn_provenance(const Comparison& c) {
    const std::vector<std::string> m = provenance_mismatches(c.reference.provenance, c.test.provenance);
    if (!m.empty()) warning(fmt::format("compare: {} (the background's error includes them)", fmt::join(m, "; ")));
}

Image sheet(const Comparison& c, const Image& heat, double ev, const HeatmapOptions& ho, ToneMap curve) {
    return render_sheet(c.reference_colour, c.test_colour, heat, ev, ho, curve,
                        sheet_panel_label("reference", c.reference.path, c.reference.provenance),
                        sheet_panel_label("test", c.test.path, c.test.provenance));
}

void run_compare(CompareArgs a) {
    map_index(a.metric);
    heatmap_options(a.heat, a.metric, false);
    const double exposure = a.exposure == "auto" ? 0 : parse_number("--exposure", a.exposure);
    const ToneMap curve = a.tonemap ? tone_map_by_name("--tonemap", *a.tonemap) : ToneMap::clip;
    const bool create_out_dir = apply_out_dir(a);
    // Each output's destination and encoding, before anything is read; those inside a DIR still to
    // be created were checked with it.
    const auto check_image = [](const std::string& path) { check_image_output_path(path); };
    const std::pair<const std::string*, void (*)(const std::string&)> checks[] = {
        {&a.json, check_output_path}, {&a.csv, check_output_path}, {&a.maps, check_exr_output_path},
        {&a.heatmap, check_image}, {&a.sheet, check_image}};
    for (const auto& [path, check] : checks)
        if (!path->empty() && !(create_out_dir && path->rfind(a.out_dir + "/", 0) == 0)) check(*path);
    if (!a.csv.empty()) check_csv_appendable(a.csv);
    check_outputs_are_not_inputs({a.json, a.csv, a.maps, a.heatmap, a.sheet}, {a.reference, a.test, a.common.mask});
    CompareOptions options = compare_options(a.common);
    options.progress = progress_bar("compare");  // on a terminal: the two reads, FLIP, SSIM and the statistics
    const Comparison c = compare_files(a.reference, a.test, options);
    warn_provenance(c);
    // Render everything before writing anything, so a failure leaves no partial set of outputs.
    const HeatmapOptions ho = heatmap_options(a.heat, a.metric, c.hdr);
    const auto& values = c.maps.get(a.metric).values;
    // The heatmap is drawn only for the outputs that show it: drawing loads OIIO (oiio_module.h).
    const bool drawn = !a.heatmap.empty() || !a.sheet.empty();
    const HeatRange range = drawn ? heatmap_range(values, c.valid, a.metric, ho) : HeatRange();
    const Image heat = drawn ? render_heatmap(values, c.maps.width, c.maps.height, c.valid, range, ho) : Image();
    // In a file the inputs' paths are relative to its directory (the report reads them from there);
    // beside a heatmap, its legend as data, so a page (glassbench report DIR) draws it as text.
    const std::string json_dir = a.json.empty() || is_standard_output(a.json) ? "" : fs::absolute(a.json).parent_path().string();
    nlohmann::ordered_json document = comparison_json(c, json_dir);
    if (!a.heatmap.empty()) document["heatmap_legend"] = heatmap_legend_json(range, ho, c.valid, c.maps.width, c.maps.height);
    const double ev = a.sheet.empty() || a.exposure != "auto" ? exposure : automatic_exposure(c.reference_colour);
    std::error_code ec;
    if (create_out_dir && !fs::create_directories(a.out_dir, ec))
        throw OutputError(a.out_dir + ": cannot create directory: " + ec.message());
    OutputBatch batch;
    const std::function<void(int, int)> progress = progress_bar("writing");
    const std::vector<std::function<void()>> stages{
        [&] { if (!a.json.empty()) batch.add_text(a.json, document.dump(2) + "\n"); },
        [&] { if (!a.maps.empty()) stage_exr(batch, a.maps, maps_image(c.maps)); },
        [&] { if (!a.heatmap.empty()) stage_image(batch, a.heatmap, heat); },
        [&] { if (!a.sheet.empty()) stage_image(batch, a.sheet, sheet(c, heat, ev, ho, curve)); },
        [&] { if (!a.csv.empty()) append_csv(batch, a.csv, c); }};
    for (std::size_t k = 0; k < stages.size(); ++k) {
        stages[k]();
        if (progress) progress(static_cast<int>(k + 1), static_cast<int>(stages.size()));
    }
    batch.commit();
    fmt::print(result_stream({a.json, a.csv}), "{}", comparison_table(c, a.metric));
}

}  // namespace

void add_compare_command(CLI::App& root) {
    auto a = std::make_shared<CompareArgs>();
    CLI::App* cmd = root.add_subcommand("compare", command_description("compare"));
    cmd->add_option("REF", a->reference, "Reference image (EXR, HDR, PNG, JPEG, TIFF)")->required();
    cmd->add_option("TEST", a->test, "Test image: same size and channels as REF")->required();
    cmd->add_option("-o,--output", a->out_dir, "Output directory: compare.json, maps.exr, heatmap.png, sheet.png");
    cmd->add_option("--json", a->json, "Write every statistic, input and option as JSON (- for stdout)");
    cmd->add_option("--csv", a->csv, "Append one row per region to this CSV file (- for stdout)");
    cmd->add_option("--maps", a->maps, "Write every per-pixel map as a channel of an EXR");
    cmd->add_option("--heatmap", a->heatmap, "Write the colour-mapped --metric map with a colour bar (.png or .exr)");
    cmd->add_option("--sheet", a->sheet, "Write reference | test | heatmap side by side (.png or .exr)");
    cmd->add_option("--metric", a->metric, "Map for the heatmap and the table (flip, abs, abs.Y, rel, ssim, ...)")
        ->check(CLI::IsMember(map_names()));
    cmd->add_option("--exposure", a->exposure, "Sheet exposure in stops, or auto (0 for LDR; HDR: the median luminance at middle grey, 0.18)");
    add_tone_map_option(cmd, a->tonemap);
    add_heatmap_options(cmd, a->heat);
    add_compare_options(cmd, a->common);
    cmd->callback([a] { run_compare(*a); });
}

}  // namespace glassbench::app
