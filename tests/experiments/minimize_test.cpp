#include <gtest/gtest.h>

#include <cmath>

#include "glassbench/experiments/minimize.h"

using namespace glassbench;

TEST(NelderMead, FindsTheMinimumOfAShiftedQuadratic) {
    const auto f = [](const std::vector<double>& x) {
        return std::pow(x[0] - 0.3, 2) + 4.0 * std::pow(x[1] + 1.2, 2) + std::pow(x[2] - 5.0, 2);
    };
    const MinimizeResult r = nelder_mead(f, {0.0, 0.0, 0.0}, {0.5, 0.5, 0.5}, {1000, 1e-14});
    // The simplex shrinks until values agree to 1e-14, i.e. coordinates to ~1e-7.
    EXPECT_NEAR(r.x[0], 0.3, 1e-5);
    EXPECT_NEAR(r.x[1], -1.2, 1e-5);
    EXPECT_NEAR(r.x[2], 5.0, 1e-5);
}

TEST(NelderMead, SolvesTheRosenbrockValley) {
    const auto f = [](const std::vector<double>& x) { return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2); };
    const MinimizeResult r = nelder_mead(f, {-1.2, 1.0}, {0.1, 0.1}, {2000, 1e-16});
    EXPECT_NEAR(r.x[0], 1.0, 1e-4);
    EXPECT_NEAR(r.x[1], 1.0, 1e-4);
}

TEST(NelderMead, NeverExceedsTheEvaluationBudgetByMoreThanOneStep) {
    int calls = 0;
    const auto f = [&](const std::vector<double>& x) { ++calls; return std::sin(x[0]) + std::cos(3.0 * x[1]); };
    const MinimizeResult r = nelder_mead(f, {0.0, 0.0}, {1.0, 1.0}, {25, 0.0});
    EXPECT_EQ(r.evaluations, calls);
    // One iteration costs at most n + 2 evaluations (a shrink), so the overshoot is bounded.
    EXPECT_LE(calls, 25 + 4);
}
