#include "segment/mask_boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace monoscan::segment {
namespace {

TEST(MaskBoundary, FirstNonTraversablePixelFromTheBottom) {
    // 4 columns x 5 rows:
    //  col 0: obstacle rows 0..1, floor below -> boundary 1
    //  col 1: all floor -> NaN
    //  col 2: floor, obstacle at row 3, floor above it -> boundary 3 (first from the bottom)
    //  col 3: unknown at row 2 above floor -> NaN (transition not known)
    Mask m(4, 5, Mask::kTraversable);
    m.at(0, 0) = m.at(1, 0) = Mask::kObstacle;
    m.at(3, 2) = Mask::kObstacle;
    m.at(2, 3) = Mask::kUnknown;
    m.at(1, 3) = Mask::kObstacle;
    const auto b = boundary_from_mask(m);
    ASSERT_EQ(b.size(), 4u);
    EXPECT_FLOAT_EQ(b[0], 1.0f);
    EXPECT_TRUE(std::isnan(b[1]));
    EXPECT_FLOAT_EQ(b[2], 3.0f);
    EXPECT_TRUE(std::isnan(b[3]));
}

TEST(MaskBoundary, ObstacleAtTheBottomRow) {
    Mask m(2, 3, Mask::kObstacle);
    const auto b = boundary_from_mask(m);
    EXPECT_FLOAT_EQ(b[0], 2.0f);
    EXPECT_FLOAT_EQ(b[1], 2.0f);
}

TEST(MaskBoundary, BadMaskIsRejected) {
    EXPECT_THROW(boundary_from_mask(Mask()), std::invalid_argument);
    Mask m(3, 3);
    m.data.pop_back();
    EXPECT_THROW(boundary_from_mask(m), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::segment
