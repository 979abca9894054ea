#include "io/images.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::expect_error;
using testing::scratch_dir;
using testing::write_text;

TEST(Images, ColorImageReadsBgrAndExpandsGrey) {
    const fs::path dir = scratch_dir();
    cv::Mat bgr(4, 6, CV_8UC3, cv::Scalar(10, 20, 30));
    cv::imwrite((dir / "c.png").string(), bgr);
    const cv::Mat c = read_color_image(dir / "c.png", 6, 4);
    EXPECT_EQ(c.type(), CV_8UC3);
    EXPECT_EQ(c.at<cv::Vec3b>(3, 5), cv::Vec3b(10, 20, 30));
    cv::imwrite((dir / "g.png").string(), cv::Mat(4, 6, CV_8UC1, cv::Scalar(77)));
    const cv::Mat g = read_color_image(dir / "g.png");
    EXPECT_EQ(g.type(), CV_8UC3);
    EXPECT_EQ(g.at<cv::Vec3b>(0, 0), cv::Vec3b(77, 77, 77));
}

TEST(Images, ColorImageBadInput) {
    const fs::path dir = scratch_dir();
    cv::imwrite((dir / "c.png").string(), cv::Mat(4, 6, CV_8UC3, cv::Scalar(0)));
    expect_error([&] { read_color_image(dir / "c.png", 640, 480); }, "c.png", 0,
                 "image is 6x4, expected 640x480");
    expect_error([&] { read_color_image(dir / "none.png"); }, "none.png", 0, "file not found");
    write_text(dir / "text.png", "this is not a PNG");
    expect_error([&] { read_color_image(dir / "text.png"); }, "text.png", 0, "not an image file");
    cv::imwrite((dir / "d.png").string(), cv::Mat(4, 6, CV_16UC1, cv::Scalar(1000)));
    expect_error([&] { read_color_image(dir / "d.png"); }, "d.png", 0, "16-bit");
    expect_error([&] { read_color_image(dir); }, dir, 0, "is a folder");
}

TEST(Images, MaskSnapsToThreeLabels) {
    EXPECT_EQ(snap_mask_value(255), 255);
    EXPECT_EQ(snap_mask_value(192), 255);
    EXPECT_EQ(snap_mask_value(191), 128);
    EXPECT_EQ(snap_mask_value(128), 128);
    EXPECT_EQ(snap_mask_value(65), 128);
    EXPECT_EQ(snap_mask_value(64), 0);
    EXPECT_EQ(snap_mask_value(0), 0);
    const fs::path dir = scratch_dir();
    cv::Mat m(2, 3, CV_8UC1);
    m.at<std::uint8_t>(0, 0) = 250;
    m.at<std::uint8_t>(0, 1) = 3;
    m.at<std::uint8_t>(0, 2) = 130;
    m.at<std::uint8_t>(1, 0) = 255;
    m.at<std::uint8_t>(1, 1) = 0;
    m.at<std::uint8_t>(1, 2) = 128;
    cv::imwrite((dir / "m.png").string(), m);
    const Mask mask = read_mask(dir / "m.png", 3, 2);
    EXPECT_EQ(mask.at(0, 0), Mask::kTraversable);
    EXPECT_EQ(mask.at(0, 1), Mask::kObstacle);
    EXPECT_EQ(mask.at(0, 2), Mask::kUnknown);
    // Greyscale saved as colour is accepted.
    cv::Mat colour;
    cv::cvtColor(m, colour, cv::COLOR_GRAY2BGR);
    cv::imwrite((dir / "mc.png").string(), colour);
    EXPECT_EQ(read_mask(dir / "mc.png").data, mask.data);
}

TEST(Images, MaskRoundTripAndConversions) {
    const fs::path dir = scratch_dir();
    Mask mask(5, 3, Mask::kUnknown);
    mask.at(0, 4) = Mask::kTraversable;
    mask.at(2, 0) = Mask::kObstacle;
    write_mask(dir / "sub" / "m.png", mask);
    const Mask back = read_mask(dir / "sub" / "m.png", 5, 3);
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.data, mask.data);
    const cv::Mat mat = mask_to_mat(mask);
    EXPECT_EQ(mat.type(), CV_8UC1);
    EXPECT_EQ(mat.at<std::uint8_t>(2, 0), Mask::kObstacle);
    EXPECT_EQ(mat_to_mask(mat).data, mask.data);
    EXPECT_THROW(mat_to_mask(cv::Mat(2, 2, CV_16UC1)), std::invalid_argument);
}

TEST(Images, MaskBadInput) {
    const fs::path dir = scratch_dir();
    cv::Mat colour(2, 2, CV_8UC3, cv::Scalar(255, 0, 255));
    cv::imwrite((dir / "c.png").string(), colour);
    expect_error([&] { read_mask(dir / "c.png"); }, "c.png", 0, "colour pixels");
    cv::imwrite((dir / "m.png").string(), cv::Mat(2, 2, CV_8UC1, cv::Scalar(0)));
    expect_error([&] { read_mask(dir / "m.png", 3, 2); }, "m.png", 0, "expected 3x2");
    cv::imwrite((dir / "d.png").string(), cv::Mat(2, 2, CV_16UC1, cv::Scalar(0)));
    expect_error([&] { read_mask(dir / "d.png"); }, "d.png", 0, "8-bit greyscale");
    expect_error([&] { read_mask(dir / "none.png"); }, "none.png", 0, "not found");
}

TEST(Images, DepthRoundTripAndBadInput) {
    const fs::path dir = scratch_dir();
    cv::Mat depth(3, 4, CV_16UC1, cv::Scalar(0));
    depth.at<std::uint16_t>(1, 2) = 65535;
    depth.at<std::uint16_t>(2, 3) = 1234;
    write_depth(dir / "d.png", depth);
    const cv::Mat back = read_depth(dir / "d.png", 4, 3);
    EXPECT_EQ(back.type(), CV_16UC1);
    EXPECT_EQ(cv::countNonZero(back != depth), 0);
    expect_error([&] { read_depth(dir / "d.png", 640, 480); }, "d.png", 0, "expected 640x480");
    cv::imwrite((dir / "e.png").string(), cv::Mat(3, 4, CV_8UC1, cv::Scalar(1)));
    expect_error([&] { read_depth(dir / "e.png"); }, "e.png", 0, "16-bit single-channel");
    EXPECT_THROW(write_depth(dir / "x.png", cv::Mat(2, 2, CV_8UC1)), std::invalid_argument);
}

TEST(Images, RealTumDepthLoads) {
    const fs::path tum = fs::path(MONOSCAN_SHARED_DATA) / "rgbd" / "tum-desk";
    if (!fs::exists(tum)) GTEST_SKIP() << "no shared data";
    const cv::Mat depth = read_depth(tum / "1_depth.png", 640, 480);
    EXPECT_GT(cv::countNonZero(depth), 640 * 480 / 2);
    const cv::Mat colour = read_color_image(tum / "1.png", 640, 480);
    EXPECT_EQ(colour.type(), CV_8UC3);
}

}  // namespace
}  // namespace monoscan::io
