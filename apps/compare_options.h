// Command-line options shared by `glassbench compare` and `glassbench check`: how two images are
// compared (FLIP mode, NaN policy, mask, thresholds, viewing conditions). Depends on CLI11 and
// the compare library.
#pragma once

#include <string>
#include <vector>

#include "glassbench/comparison.h"

namespace CLI {
class App;
}

namespace glassbench::app {

struct CompareCli {
    std::string flip = "auto";          // auto, ldr or hdr
    std::string nonfinite = "error";    // error or exclude
    std::string mask;                   // mask image; default: the coverage channel
    std::vector<double> thresholds{0.01, 0.05, 0.1};
    double ppd = 0;                     // pixels per degree; 0: FLIP's default 67.02
    int silhouette_radius = 2;
};

// Registers the shared options on cmd, storing into o.
void add_compare_options(CLI::App* cmd, CompareCli& o);

// The library options the parsed values stand for.
CompareOptions compare_options(const CompareCli& o);

}  // namespace glassbench::app
