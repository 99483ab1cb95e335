#include "glassbench/experiments/minimize.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "glassbench/core/error.h"

namespace glassbench {

namespace {

std::vector<double> affine(const std::vector<double>& a, const std::vector<double>& b, double t) {
    std::vector<double> r(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) r[k] = a[k] + t * (b[k] - a[k]);
    return r;
}

}  // namespace

MinimizeResult nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> start,
                           const std::vector<double>& step, const MinimizeOptions& options) {
    const std::size_t n = start.size();
    if (n == 0 || step.size() != n) throw Error("nelder_mead: start and step must have the same, non-zero size");
    MinimizeResult result;
    const auto eval = [&](const std::vector<double>& x) { ++result.evaluations; return f(x); };
    std::vector<std::vector<double>> simplex{start};
    for (std::size_t k = 0; k < n; ++k) {
        simplex.push_back(start);
        simplex.back()[k] += step[k];
    }
    std::vector<double> values;
    for (const auto& x : simplex) values.push_back(eval(x));
    while (result.evaluations < options.max_evaluations) {
        std::vector<std::size_t> order(n + 1);
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
        const std::size_t best = order.front(), worst = order.back(), second = order[n - 1];
        if (std::abs(values[worst] - values[best]) < options.tolerance) break;
        std::vector<double> centroid(n, 0.0);
        for (std::size_t k : order)
            if (k != worst)
                for (std::size_t d = 0; d < n; ++d) centroid[d] += simplex[k][d] / n;
        // Reflect the worst point through the centroid of the others; expand, contract or shrink.
        const auto reflected = affine(centroid, simplex[worst], -1.0);
        const double fr = eval(reflected);
        if (fr < values[best]) {
            const auto expanded = affine(centroid, simplex[worst], -2.0);
            const double fe = eval(expanded);
            simplex[worst] = fe < fr ? expanded : reflected;
            values[worst] = std::min(fe, fr);
        } else if (fr < values[second]) {
            simplex[worst] = reflected;
            values[worst] = fr;
        } else {
            const auto contracted = affine(centroid, fr < values[worst] ? reflected : simplex[worst], 0.5);
            const double fc = eval(contracted);
            if (fc < std::min(fr, values[worst])) {
                simplex[worst] = contracted;
                values[worst] = fc;
            } else {
                for (std::size_t k = 0; k <= n; ++k)
                    if (k != best) {
                        simplex[k] = affine(simplex[best], simplex[k], 0.5);
                        values[k] = eval(simplex[k]);
                    }
            }
        }
    }
    const auto best = std::min_element(values.begin(), values.end()) - values.begin();
    result.x = simplex[best];
    result.value = values[best];
    return result;
}

}  // namespace glassbench
