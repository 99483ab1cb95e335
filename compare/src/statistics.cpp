#include "glassbench/compare/statistics.h"

#include <algorithm>
#include <cmath>

namespace glassbench {

namespace {

// 0-based index of the nearest-rank percentile p of n values: ceil(p n) - 1, within [0, n - 1].
std::size_t rank_index(std::size_t n, double p) {
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n)));
    return std::clamp<std::size_t>(rank, 1, n) - 1;
}

}  // namespace

double nearest_rank(std::vector<float>& values, double p) {
    if (values.empty()) return 0;
    const auto nth = values.begin() + static_cast<std::ptrdiff_t>(rank_index(values.size(), p));
    std::nth_element(values.begin(), nth, values.end());
    return *nth;
}

double weighted_percentile(const std::vector<float>& sorted, double p) {
    double total = 0;
    for (float v : sorted) total += v;
    if (total <= 0) return 0;
    double sum = 0;
    for (float v : sorted) {
        sum += v;
        if (sum >= p * total) return v;
    }
    return sorted.back();
}

MapStats compute_map_stats(FloatView values, int width, const std::vector<unsigned char>& select,
                           const StatsOptions& options) {
    MapStats s;
    // Reused per thread: a fresh multi-megabyte buffer per (map, region) costs more in page faults
    // than the statistics themselves.
    thread_local std::vector<float> picked;
    picked.clear();
    picked.reserve(values.size());
    double sum = 0, sum_sq = 0;
    std::size_t arg_max = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!select.empty() && !select[i]) continue;
        const float v = values[i];
        if (picked.empty() || v > s.max) {
            s.max = v;
            arg_max = i;
        }
        picked.push_back(v);
        sum += v;
        sum_sq += static_cast<double>(v) * v;
    }
    s.fraction_over.assign(options.thresholds.size(), 0.0);
    s.count = picked.size();
    if (picked.empty()) return s;
    const double n = static_cast<double>(s.count);
    s.mean = sum / n;
    s.rms = std::sqrt(sum_sq / n);
    s.max_x = static_cast<int>(arg_max % width);
    s.max_y = static_cast<int>(arg_max / width);
    s.min = *std::min_element(picked.begin(), picked.end());
    for (std::size_t t = 0; t < options.thresholds.size(); ++t) {
        const double limit = options.thresholds[t];
        const auto above = std::count_if(picked.begin(), picked.end(), [&](float v) { return v > limit; });
        s.fraction_over[t] = static_cast<double>(above) / n;
    }
    // Ascending ranks, each selected within the part right of the previous one (everything there
    // is >= the previous value), so the five selections cost about 2.5 passes instead of 5.
    double* const targets[] = {&s.p25, &s.median, &s.p75, &s.p95, &s.p99};
    const double ps[] = {0.25, 0.5, 0.75, 0.95, 0.99};
    auto from = picked.begin();
    for (int k = 0; k < 5; ++k) {
        const auto nth = picked.begin() + static_cast<std::ptrdiff_t>(rank_index(picked.size(), ps[k]));
        std::nth_element(from, nth, picked.end());
        *targets[k] = *nth;
        from = nth;
    }
    if (options.weighted && s.min >= 0) {
        std::sort(picked.begin(), picked.end());
        s.has_weighted = true;
        s.weighted_median = weighted_percentile(picked, 0.5);
        s.weighted_q1 = weighted_percentile(picked, 0.25);
        s.weighted_q3 = weighted_percentile(picked, 0.75);
    }
    return s;
}

}  // namespace glassbench
