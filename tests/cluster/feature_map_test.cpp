#include "cluster/feature_map.hpp"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace monoscan::cluster {
namespace {

TEST(FeatureMap, CellsAreContiguousVectorsInRowMajorOrder) {
    FeatureMap map(2, 3, 4, 8);
    map.at(1, 2)[3] = 7.0f;
    EXPECT_EQ(map.values[(1 * 3 + 2) * 4 + 3], 7.0f);
    EXPECT_EQ(map.cells(), 6u);
    EXPECT_NO_THROW(map.validate());
}

TEST(FeatureMap, RefusesBadSizesAndNonFiniteValues) {
    EXPECT_THROW(FeatureMap(0, 3, 4, 8), std::invalid_argument);
    FeatureMap map(1, 1, 2, 8);
    map.values[1] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(map.validate(), std::invalid_argument);
    map.values.pop_back();
    EXPECT_THROW(map.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::cluster
