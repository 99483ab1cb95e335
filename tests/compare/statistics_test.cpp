#include <gtest/gtest.h>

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

}  // namespace
}  // namespace glassbench
