#include "glassbench/compare/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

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

namespace {

// Orders floats as unsigned integers: flips every bit of negatives and the sign bit of the rest,
// branch-free. v + 0 turns -0 into +0 (they compare equal); NaN never reaches the statistics
// (inputs are sanitised).
std::uint32_t order_key(float v) {
    const float w = v + 0.0f;
    std::uint32_t u;
    std::memcpy(&u, &w, sizeof u);
    return u ^ ((0u - (u >> 31)) | 0x80000000u);
}

float from_key(std::uint32_t key) {
    const std::uint32_t u = (key & 0x80000000u) ? key & 0x7FFFFFFFu : ~key;
    float v;
    std::memcpy(&v, &u, sizeof v);
    return v;
}

// Sorts ascending by order key (so as std::sort does for non-NaN floats, -0 and +0 being equal)
// in three stable counting passes of 11 bits, several times faster than comparison sorting.
void radix_sort(std::vector<float>& values) {
    thread_local std::vector<std::uint32_t> keys, spare;
    const std::size_t n = values.size();
    keys.resize(n);
    spare.resize(n);
    for (std::size_t i = 0; i < n; ++i) keys[i] = order_key(values[i]);
    for (int shift = 0; shift < 32; shift += 11) {
        std::size_t counts[2048] = {};
        for (std::size_t i = 0; i < n; ++i) ++counts[(keys[i] >> shift) & 2047];
        std::size_t at = 0;
        for (auto& c : counts) at += std::exchange(c, at);
        for (std::size_t i = 0; i < n; ++i) spare[counts[(keys[i] >> shift) & 2047]++] = keys[i];
        keys.swap(spare);
    }
    for (std::size_t i = 0; i < n; ++i) values[i] = from_key(keys[i]);
}

constexpr std::size_t half_count = std::size_t{1} << 16;  // 256 KB of counts per histogram, in L2

// Walks a histogram of 65536 counts, `below` values lying under its first bin, and stores for
// each of the ascending ranks[k..] that falls in it the bin and the count below that bin.
template <typename F>
void locate(const std::vector<std::uint32_t>& counts, std::size_t below, const std::size_t* ranks, std::size_t n,
            F&& found) {
    std::size_t k = 0;
    for (std::size_t b = 0; b < half_count && k < n; ++b) {
        while (k < n && ranks[k] < below + counts[b]) found(k++, b, below);
        below += counts[b];
    }
}

// The values at the given ascending 0-based ranks of `values`, exactly as nth_element gives them,
// in two passes: one counts the values per top 16 bits of their order key, which locates each
// rank's bin; the second counts the low 16 bits of the values in those few bins, which locates
// each rank's key, that is its value. No pass moves or compares values.
void ranked_values(const float* values, std::size_t n, const std::size_t (&ranks)[5], double* const (&out)[5]) {
    thread_local std::vector<std::uint32_t> high, low[5];
    high.assign(half_count, 0);
    for (std::size_t i = 0; i < n; ++i) ++high[order_key(values[i]) >> 16];
    std::size_t bin[5], below[5], distinct[5], nd = 0, which[5];
    locate(high, 0, ranks, 5, [&](std::size_t k, std::size_t b, std::size_t under) {
        bin[k] = b;
        below[k] = under;
        if (nd == 0 || distinct[nd - 1] != b) distinct[nd++] = b;
        which[k] = nd - 1;
    });
    for (std::size_t d = 0; d < nd; ++d) low[d].assign(half_count, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t key = order_key(values[i]);
        for (std::size_t d = 0; d < nd; ++d)
            if ((key >> 16) == distinct[d]) ++low[d][key & 0xFFFFu];
    }
    for (std::size_t k = 0; k < 5; ++k) {
        const std::size_t r = ranks[k];
        locate(low[which[k]], below[k], &r, 1, [&](std::size_t, std::size_t b, std::size_t) {
            *out[k] = from_key(static_cast<std::uint32_t>(bin[k] << 16 | b));
        });
    }
}

// The nearest-rank p25, median, p75, p95 and p99 of picked[0, n); may reorder picked.
void percentiles(float* picked, std::size_t n, MapStats& s) {
    const double ps[] = {0.25, 0.5, 0.75, 0.95, 0.99};
    std::size_t ranks[5];
    for (int k = 0; k < 5; ++k) ranks[k] = rank_index(n, ps[k]);
    double* const targets[] = {&s.p25, &s.median, &s.p75, &s.p95, &s.p99};
    if (n >= (std::size_t{1} << 15)) {
        ranked_values(picked, n, ranks, targets);
    } else {
        // Below this size a histogram's 65536 bins cost more than selecting. Ascending ranks, each
        // selected within the part right of the previous one (everything there is >= it).
        float* from = picked;
        for (int k = 0; k < 5; ++k) {
            std::nth_element(from, picked + ranks[k], picked + n);
            *targets[k] = picked[ranks[k]] + 0.0f;  // -0 reads as +0, as ranked_values gives it
            from = picked + ranks[k];
        }
    }
}

}  // namespace

MapStats compute_map_stats(FloatView values, int width, const std::vector<unsigned char>& select,
                           const StatsOptions& options) {
    MapStats s;
    // Reused per thread: a fresh multi-megabyte buffer per (map, region) costs more in page faults
    // than the statistics themselves.
    thread_local std::vector<float> picked_buffer;
    picked_buffer.resize(values.size());
    float* const picked = picked_buffer.data();
    std::size_t n = 0, arg_max = 0;
    float max = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!select.empty() && !select[i]) continue;
        const float v = values[i];
        if (n == 0 || v > max) {
            max = v;
            arg_max = i;
        }
        picked[n++] = v;
    }
    const std::size_t nt = options.thresholds.size();
    s.fraction_over.assign(nt, 0.0);
    s.count = n;
    if (n == 0) return s;
    double sum = 0, sum_sq = 0;
    float min = picked[0];
    for (std::size_t i = 0; i < n; ++i) {
        const float v = picked[i];
        min = std::min(min, v);
        sum += v;
        sum_sq += static_cast<double>(v) * v;
    }
    for (std::size_t t = 0; t < nt; ++t) {
        // v > limit exactly when v > the largest float not above limit: a float compare vectorises.
        const double limit = options.thresholds[t];
        float below_limit = static_cast<float>(limit);
        if (static_cast<double>(below_limit) > limit) below_limit = std::nextafter(below_limit, -INFINITY);
        std::size_t above = 0;
        for (std::size_t i = 0; i < n; ++i) above += picked[i] > below_limit;
        s.fraction_over[t] = static_cast<double>(above) / static_cast<double>(n);
    }
    s.max = max;
    s.min = min;
    s.mean = sum / static_cast<double>(n);
    s.rms = std::sqrt(sum_sq / static_cast<double>(n));
    s.max_x = static_cast<int>(arg_max % width);
    s.max_y = static_cast<int>(arg_max / width);
    percentiles(picked, n, s);
    if (options.weighted && s.min >= 0) {
        std::vector<float>& sorted = picked_buffer;
        sorted.resize(n);  // shrinks: the buffer keeps its storage
        radix_sort(sorted);
        s.has_weighted = true;
        s.weighted_median = weighted_percentile(sorted, 0.5);
        s.weighted_q1 = weighted_percentile(sorted, 0.25);
        s.weighted_q3 = weighted_percentile(sorted, 0.75);
    }
    return s;
}

}  // namespace glassbench
