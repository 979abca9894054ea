#include "segment/mask_boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>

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

// The traversability image's boundary agrees with the mask's on the same labels (255 -> 1,
// 0 -> 0, 128 -> NaN), on a random mask, column by column.
TEST(BoundaryFromProbability, AgreesWithTheMaskBoundary) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> pick(0, 9);
    Mask m(23, 17, Mask::kTraversable);
    cv::Mat p(17, 23, CV_32FC1);
    for (int r = 0; r < m.height; ++r) {
        for (int c = 0; c < m.width; ++c) {
            const int v = pick(rng);
            const std::uint8_t label =
                v < 7 ? Mask::kTraversable : (v < 9 ? Mask::kObstacle : Mask::kUnknown);
            m.at(r, c) = label;
            p.at<float>(r, c) = label == Mask::kTraversable ? 0.9f
                                : label == Mask::kObstacle
                                    ? 0.1f
                                    : std::numeric_limits<float>::quiet_NaN();
        }
    }
    const auto want = boundary_from_mask(m);
    const auto got = boundary_from_probability(p);
    ASSERT_EQ(got.size(), want.size());
    int finite = 0;
    for (std::size_t c = 0; c < want.size(); ++c) {
        if (std::isnan(want[c])) {
            EXPECT_TRUE(std::isnan(got[c])) << c;
        } else {
            EXPECT_EQ(got[c], want[c]) << c;
            ++finite;
        }
    }
    EXPECT_GT(finite, 5);
}

TEST(BoundaryFromProbability, ThresholdAndBadInput) {
    cv::Mat p(4, 2, CV_32FC1, cv::Scalar(0.6f));
    p.at<float>(1, 0) = 0.4f;
    const auto b = boundary_from_probability(p, 0.5f);
    EXPECT_EQ(b[0], 1.0f);
    EXPECT_TRUE(std::isnan(b[1]));
    EXPECT_EQ(boundary_from_probability(p, 0.7f)[1], 3.0f);
    EXPECT_THROW(boundary_from_probability(cv::Mat()), std::invalid_argument);
    EXPECT_THROW(boundary_from_probability(cv::Mat(2, 2, CV_8UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::segment

namespace monoscan::segment {
namespace {

TEST(MaskFromBoundary, InvertsBoundaryFromMaskOnRandomBoundaries) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> row(-1, 11);  // -1: no boundary (NaN)
    const int width = 9, height = 12;
    std::vector<int> columns;
    std::vector<float> rows;
    for (int c = 0; c < width; ++c) {
        columns.push_back(c);
        const int r = row(rng);
        rows.push_back(r < 0 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(r));
    }
    const Mask mask = mask_from_boundary(columns, rows, width, height);
    const std::vector<float> back = boundary_from_mask(mask);
    for (int c = 0; c < width; ++c) {
        if (std::isnan(rows[c])) {
            EXPECT_TRUE(std::isnan(back[c])) << "column " << c;
            EXPECT_EQ(mask.at(height - 1, c), Mask::kUnknown);
        } else {
            EXPECT_EQ(back[c], rows[c]) << "column " << c;
        }
    }
}

TEST(MaskFromBoundary, FractionalRowsColumnsLeftOutAndBadInput) {
    const Mask mask = mask_from_boundary({1}, {2.5f}, 3, 5);
    EXPECT_EQ(mask.at(2, 1), Mask::kObstacle);     // row 2 is above 2.5
    EXPECT_EQ(mask.at(3, 1), Mask::kTraversable);  // row 3 is below it
    EXPECT_EQ(mask.at(4, 0), Mask::kUnknown);      // column 0 has no beam
    EXPECT_THROW((void)mask_from_boundary({3}, {1.0f}, 3, 5), std::invalid_argument);
    EXPECT_THROW((void)mask_from_boundary({0, 1}, {1.0f}, 3, 5), std::invalid_argument);
    EXPECT_THROW((void)mask_from_boundary({}, {}, 0, 5), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::segment
