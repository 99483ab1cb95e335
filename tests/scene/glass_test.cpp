#include <gtest/gtest.h>

#include "glassbench/core/error.h"
#include "glassbench/scene/glass.h"

using namespace glassbench;

// Catalogue values at the helium d line (587.56 nm): N-BK7 1.5168, F2 1.6200, fused silica 1.4585,
// quoted to 4 decimals, hence the 1e-4 tolerance.
TEST(Glass, SellmeierReproducesCatalogueIndicesAtTheDLine) {
    EXPECT_NEAR(sellmeier_index("BK7", 587.56), 1.5168, 1e-4);
    EXPECT_NEAR(sellmeier_index("F2", 587.56), 1.6200, 1e-4);
    EXPECT_NEAR(sellmeier_index("fused_silica", 587.56), 1.4585, 1e-4);
}

TEST(Glass, IndexFallsWithWavelength) {
    const glm::dvec3 n = sellmeier_indices("BK7", {700.0, 546.1, 435.8});
    EXPECT_LT(n.x, n.y);
    EXPECT_LT(n.y, n.z);
}

TEST(Glass, UnknownGlassOrWavelengthIsBadInput) {
    EXPECT_THROW(sellmeier_index("unobtainium", 550.0), InputError);
    EXPECT_THROW(sellmeier_index("BK7", 100.0), InputError);
}
