#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "glassbench/compare/statistics.h"

namespace glassbench {
namespace {

TEST(Statistics, NearestRankPercentilesOfOneToHundred) {
    std::vector<float> v;
    for (int i = 100; i >= 1; --i) v.push_back(static_cast<float>(i));
    EXPECT_EQ(nearest_rank(v, 0.5), 50);
    EXPECT_EQ(nearest_rank(v, 0.95), 95);
    EXPECT_EQ(nearest_rank(v, 0.99), 99);
    EXPECT_EQ(nearest_rank(v, 1.0), 100);
    EXPECT_EQ(nearest_rank(v, 0.0), 1);
}

TEST(Statistics, WeightedMedianIsWhereHalfTheErrorMassLies) {
    // Values 1, 1, 1, 1, 4: total mass 8; 1+1+1+1 = 4 reaches half, so the weighted median is 1,
    // while the 0.75 weighted quantile needs 6 and lands on 4.
    const std::vector<float> sorted{1, 1, 1, 1, 4};
    EXPECT_EQ(weighted_percentile(sorted, 0.5), 1);
    EXPECT_EQ(weighted_percentile(sorted, 0.75), 4);
    EXPECT_EQ(weighted_percentile({0, 0, 0}, 0.5), 0);
}

TEST(Statistics, SelectionMeanRmsMaxLocationAndFractions) {
    // 4x2 map, select the right column pair.
    const std::vector<float> v{0, 0, 3, 4, 0, 0, 0, 1};
    const std::vector<unsigned char> sel{0, 0, 1, 1, 0, 0, 1, 1};
    StatsOptions o;
    o.thresholds = {0.5, 3.5};
    o.weighted = true;
    const MapStats s = compute_map_stats(v, 4, sel, o);
    EXPECT_EQ(s.count, 4u);
    EXPECT_DOUBLE_EQ(s.mean, 2.0);
    EXPECT_DOUBLE_EQ(s.rms, std::sqrt(26.0 / 4));
    EXPECT_EQ(s.max, 4);
    EXPECT_EQ(s.max_x, 3);
    EXPECT_EQ(s.max_y, 0);
    EXPECT_EQ(s.min, 0);
    EXPECT_DOUBLE_EQ(s.fraction_over[0], 0.75);
    EXPECT_DOUBLE_EQ(s.fraction_over[1], 0.25);
    EXPECT_TRUE(s.has_weighted);
    EXPECT_EQ(s.weighted_median, 3);  // mass 8: 0+1 = 1, +3 = 4 reaches half
}

TEST(Statistics, EmptySelectionGivesZeroCount) {
    const std::vector<float> v{1, 2};
    const MapStats s = compute_map_stats(v, 2, {0, 0}, {});
    EXPECT_EQ(s.count, 0u);
    EXPECT_EQ(s.max_x, -1);
    EXPECT_EQ(s.fraction_over.size(), 3u);
}

TEST(Statistics, PsnrOfZeroMseIsInfinite) {
    EXPECT_TRUE(std::isinf(psnr_from_mse(0)));
    EXPECT_DOUBLE_EQ(psnr_from_mse(0.01), 20.0);
}

TEST(Statistics, PercentilesEqualTheSortedValuesAtTheirRanks) {
    // Negative, repeated and widely spread values, many in one bucket of the rank search: every
    // percentile must be exactly the sorted list's element at rank ceil(p n) - 1, below and above
    // the size where compute_map_stats switches from selection to its histogram.
    for (const int count : {20011, 70001}) {
        std::vector<float> values;
        unsigned state = 12345;
        for (int i = 0; i < count; ++i) {
            state = state * 1664525u + 1013904223u;
            const float u = static_cast<float>(state >> 8) / 16777216.0f;
            values.push_back(i % 7 == 0 ? 0.5f : i % 5 == 0 ? -std::exp2(40 * u - 20) : (u - 0.3f) * 1e-3f);
        }
        std::vector<float> sorted = values;
        std::sort(sorted.begin(), sorted.end());
        const MapStats s = compute_map_stats(values, 101, {}, StatsOptions{});
        const auto at = [&](double p) { return sorted[static_cast<std::size_t>(std::ceil(p * sorted.size())) - 1]; };
        EXPECT_EQ(s.p25, at(0.25)) << count;
        EXPECT_EQ(s.median, at(0.5)) << count;
        EXPECT_EQ(s.p75, at(0.75)) << count;
        EXPECT_EQ(s.p95, at(0.95)) << count;
        EXPECT_EQ(s.p99, at(0.99)) << count;
        EXPECT_EQ(s.min, sorted.front()) << count;
        EXPECT_EQ(s.max, sorted.back()) << count;
        // The weighted percentiles sort the values (non-negative ones) by radix: as std::sort does.
        for (float& v : values) v = std::fabs(v);
        for (float& v : sorted) v = std::fabs(v);
        std::sort(sorted.begin(), sorted.end());
        StatsOptions weighted;
        weighted.weighted = true;
        const MapStats w = compute_map_stats(values, 101, {}, weighted);
        EXPECT_EQ(w.weighted_median, weighted_percentile(sorted, 0.5)) << count;
        EXPECT_EQ(w.weighted_q1, weighted_percentile(sorted, 0.25)) << count;
        EXPECT_EQ(w.weighted_q3, weighted_percentile(sorted, 0.75)) << count;
    }
}

}  // namespace
}  // namespace glassbench
