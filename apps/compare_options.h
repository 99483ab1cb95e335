// Command-line options shared by `glassbench compare` and `glassbench check`: how two images are
// compared (FLIP mode, NaN policy, mask, thresholds, viewing conditions). Depends on CLI11 and
// the compare library.
#pragma once

#include <string>
#include <vector>

#include "glassbench/compare/comparison.h"
#include "glassbench/compare/heatmap.h"

namespace CLI {
class App;
class Validator;
}

namespace glassbench::app {

struct CompareCli {
    std::string flip = "auto";          // auto, ldr or hdr
    std::string nonfinite = "error";    // error or exclude
    std::string mask;                   // mask image; default: the coverage channel
    std::vector<double> thresholds{0.01, 0.05, 0.1};
    double ppd = 0;                     // pixels per degree; 0: FLIP's default 67.02
    double relative_epsilon = 0.01;     // ε of the relative difference |t - r| / (|r| + ε)
    int silhouette_radius = 2;
};

// Registers the shared options on cmd, storing into o.
void add_compare_options(CLI::App* cmd, CompareCli& o);

// The library options the parsed values stand for.
CompareOptions compare_options(const CompareCli& o);

struct HeatmapCli {
    std::string colormap = "magma";
    std::vector<double> range;  // lo, hi; empty: automatic
    bool log = false;
};

// Registers --colormap, --range lo,hi|auto and --log.
void add_heatmap_options(CLI::App* cmd, HeatmapCli& o);

// Heatmap options for `metric` (the title names HDR- or LDR-FLIP); validates the range.
HeatmapOptions heatmap_options(const HeatmapCli& o, const std::string& metric, bool hdr);

// A whole-string finite number; throws InputError naming the option otherwise.
double parse_number(const std::string& option, const std::string& text);

// CLI11 validator: the value is a finite number (CLI::Range lets NaN through: every comparison
// with NaN is false). Every floating-point option uses it before its range.
const CLI::Validator& finite_number();

}  // namespace glassbench::app
