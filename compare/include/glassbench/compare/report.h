// Reports of a Comparison: the JSON document (schema in docs/compare.md), a readable table for
// stdout and rows appended to a CSV file. Depends on nlohmann-json.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glassbench/compare/comparison.h"
#include "glassbench/compare/heatmap.h"

namespace glassbench {

class OutputBatch;

// Every input, option and statistic of the comparison; infinite values (PSNR of identical images)
// are written as null. With a base_dir (the directory the document is written to) the inputs'
// paths are relative to it (absolute where none is), so a reader finds them from the document's
// own location whatever its working directory; without, as the comparison was given them.
nlohmann::ordered_json comparison_json(const Comparison& comparison, const std::string& base_dir = "");

// A heatmap's legend as data for pages (the sweep's rows, the report): {"map": [w, h] (the map's
// pixels at the top left of the PNG), "heading": [...], "ticks": [{"position", "label"}],
// "notes": [...], "colours": ["#rrggbb", ...] bottom to top}.
nlohmann::ordered_json heat_legend_json(const HeatLegend& legend, int map_width, int map_height);

// The legend data of the map render_heatmap(values, width, height, valid, range, options) draws:
// heat_legend_json of its heat_legend (excluded when any valid[i] is 0). The sweep's rows and
// compare.json carry it as "heatmap_legend".
nlohmann::ordered_json heatmap_legend_json(const HeatRange& range, const HeatmapOptions& options,
                                           const std::vector<unsigned char>& valid, int width, int height);

// A table with one row per region: pixels, mean |d|, RMSE, PSNR, SSIM, FLIP mean and weighted
// median, then median, p95, p99, max (with location) and fractions over thresholds of `metric`.
std::string comparison_table(const Comparison& comparison, const std::string& metric);

// Stages in `batch` the CSV file at path with one row per region appended, the header first if the
// file does not exist or is empty (a special file such as /dev/stdout gets the header and rows):
// reference, test, flip, region, pixels, then the quantities listed in docs/compare.md. An
// existing file whose first line is another header is refused (InputError) rather than extended
// with mismatched columns.
void append_csv(OutputBatch& batch, const std::string& path, const Comparison& comparison);

// The checks append_csv makes before writing (directory writable, existing header matches), so a
// caller can refuse before producing any output.
void check_csv_appendable(const std::string& path);

}  // namespace glassbench
