// Statistics of one per-pixel map over a selection of pixels: mean, RMS, extremes with their
// location, percentiles, FLIP's value-weighted percentiles and the fraction over thresholds.
// Depends on the standard library only.
#pragma once

#include <cstddef>
#include <cmath>
#include <limits>
#include <vector>

#include "glassbench/compare/metrics.h"

namespace glassbench {

struct StatsOptions {
    std::vector<double> thresholds{0.01, 0.05, 0.1};  // fraction of pixels with value > t is reported
    bool weighted = false;  // also compute the value-weighted percentiles (a full sort; used for FLIP)
};

struct MapStats {
    std::size_t count = 0;  // pixels selected; every other field is 0 (or -1) when count is 0
    double mean = 0;
    double rms = 0;         // sqrt(mean(v^2))
    double min = 0;
    double max = 0;
    int max_x = -1;         // first pixel (row-major from the top) holding the maximum
    int max_y = -1;
    double median = 0;      // nearest-rank percentiles: the value at rank ceil(p n) of the sorted values
    double p25 = 0;
    double p75 = 0;
    double p95 = 0;
    double p99 = 0;
    bool has_weighted = false;   // the three fields below were computed (StatsOptions::weighted)
    double weighted_median = 0;  // value-weighted percentiles (each value weighs itself), FLIP's convention
    double weighted_q1 = 0;
    double weighted_q3 = 0;
    std::vector<double> fraction_over;  // one per StatsOptions::thresholds, in [0, 1]
};

// Statistics of values[i] over the pixels with select[i] != 0 (select empty: all pixels).
// width locates the maximum. Values must be finite where selected.
MapStats compute_map_stats(FloatView values, int width, const std::vector<unsigned char>& select,
                           const StatsOptions& options);

// Nearest-rank percentile p in [0, 1]: the value at rank ceil(p n) (1-based) of the values in
// ascending order. Reorders values (selection, not a full sort).
double nearest_rank(std::vector<float>& values, double p);

// Smallest value v of sorted (ascending, non-negative) such that the sum of values <= v is at
// least p times the total sum; 0 when the total is 0.
double weighted_percentile(const std::vector<float>& sorted, double p);

// 10 log10(peak^2 / mse); +infinity when mse is 0.
inline double psnr_from_mse(double mse, double peak = 1.0) {
    return mse > 0 ? 10.0 * std::log10(peak * peak / mse) : std::numeric_limits<double>::infinity();
}

}  // namespace glassbench
