#include "cluster/network_input.hpp"

#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace monoscan::cluster {
namespace {

RgbdIrImages frame(bool with_ir) {
    RgbdIrImages f;
    f.colour = cv::Mat(4, 6, CV_8UC3, cv::Scalar(0, 51, 255));
    f.depth_mm = cv::Mat(4, 6, CV_16UC1, cv::Scalar(2000));
    f.depth_mm.at<uint16_t>(0, 0) = 4001;  // beyond the 4 m the thesis expects: no reading
    f.depth_mm.at<uint16_t>(0, 1) = 4000;
    if (with_ir) f.infrared = cv::Mat(4, 6, CV_16UC1, cv::Scalar(65535));
    return f;
}

TEST(NetworkInput, ScalesEveryChannelToUnitRangeAndZeroesFarDepth) {
    const cv::Mat in = prepare_network_input(frame(true));
    ASSERT_EQ(in.type(), CV_32FC(5));
    const auto* px = in.ptr<float>(0);
    EXPECT_FLOAT_EQ(px[0], 0.0f);          // B
    EXPECT_FLOAT_EQ(px[1], 51.0f / 255);   // G
    EXPECT_FLOAT_EQ(px[2], 1.0f);          // R
    EXPECT_FLOAT_EQ(px[3], 0.0f);          // 4001 mm is out of range
    EXPECT_FLOAT_EQ(px[5 + 3], 1.0f);      // 4000 mm is the top of the range
    EXPECT_FLOAT_EQ(px[2 * 5 + 3], 0.5f);  // 2000 mm
    EXPECT_FLOAT_EQ(px[4], 1.0f);          // IR
}

TEST(NetworkInput, FourChannelsWithoutInfraredAndCropsToTheCommonView) {
    NetworkInputConfig config;
    config.common_fov = cv::Rect(1, 1, 4, 2);
    const cv::Mat in = prepare_network_input(frame(false), config);
    EXPECT_EQ(in.type(), CV_32FC4);
    EXPECT_EQ(in.size(), cv::Size(4, 2));
}

TEST(NetworkInput, RefusesMissingOrMismatchedImages) {
    RgbdIrImages f = frame(true);
    f.depth_mm = cv::Mat();
    EXPECT_THROW((void)prepare_network_input(f), std::invalid_argument);
    f = frame(true);
    f.depth_mm = cv::Mat(5, 6, CV_16UC1, cv::Scalar(1));
    EXPECT_THROW((void)prepare_network_input(f), std::invalid_argument);
    f = frame(true);
    f.infrared = cv::Mat(4, 6, CV_8UC1, cv::Scalar(1));
    EXPECT_THROW((void)prepare_network_input(f), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::cluster
