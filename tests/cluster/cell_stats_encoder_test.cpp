#include "cluster/cell_stats_encoder.hpp"

#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace monoscan::cluster {
namespace {

TEST(CellStatsEncoder, MeanAndSpreadOfEveryChannelPerCell) {
    cv::Mat in(16, 24, CV_32FC4, cv::Scalar(0.25, 0.5, 0.75, 1.0));
    // The second cell's first channel is a checkerboard of 0 and 1: mean 0.5, deviation 0.5.
    for (int y = 0; y < 8; ++y)
        for (int x = 8; x < 16; ++x) in.at<cv::Vec4f>(y, x)[0] = static_cast<float>((x + y) % 2);
    const CellStatsEncoder enc(4, 8);
    const FeatureMap m = enc.encode(in);
    ASSERT_EQ(m.rows, 2);
    ASSERT_EQ(m.cols, 3);
    ASSERT_EQ(m.dim, 8);
    EXPECT_FLOAT_EQ(m.at(0, 0)[0], 0.25f);
    EXPECT_FLOAT_EQ(m.at(0, 0)[3], 1.0f);
    EXPECT_NEAR(m.at(0, 0)[4], 0.0f, 1e-6);
    EXPECT_NEAR(m.at(0, 1)[0], 0.5f, 1e-6);
    EXPECT_NEAR(m.at(0, 1)[4], 0.5f, 1e-6);
    EXPECT_NO_THROW(m.validate());
}

TEST(CellStatsEncoder, RejectsOtherChannelCountsAndTooSmallImages) {
    EXPECT_THROW(CellStatsEncoder(3), std::invalid_argument);
    const CellStatsEncoder enc(5);
    EXPECT_THROW((void)enc.encode(cv::Mat(16, 16, CV_32FC4)), std::invalid_argument);
    EXPECT_THROW((void)enc.encode(cv::Mat(4, 16, CV_32FC(5))), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::cluster
