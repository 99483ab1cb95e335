// Derivative-free minimisation (Nelder–Mead simplex, Nelder & Mead, Computer Journal 7, 1965,
// with the standard coefficients 1, 2, 0.5, 0.5), for fitting a few parameters to rendered error.
// Depends on the standard library only.
#pragma once

#include <functional>
#include <vector>

namespace glassbench {

struct MinimizeOptions {
    int max_evaluations = 200;   // the objective is called at most this often
    double tolerance = 1e-6;     // stop when the simplex's values differ by less than this
};

struct MinimizeResult {
    std::vector<double> x;       // best point found
    double value = 0.0;          // objective there
    int evaluations = 0;         // objective calls made
};

// Minimises f from `start` with initial steps `step` per coordinate.
MinimizeResult nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> start,
                           const std::vector<double>& step, const MinimizeOptions& options = {});

}  // namespace glassbench
