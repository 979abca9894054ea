#include "sim/contact_sheet.hpp"

#include <gtest/gtest.h>

namespace monoscan::sim {
namespace {

RenderedFrame fake_frame() {
    RenderedFrame f;
    f.image = cv::Mat(40, 60, CV_8UC3, cv::Scalar(100, 100, 100));
    f.mask = Mask(60, 40, Mask::kTraversable);
    for (int v = 0; v < 20; ++v)
        for (int u = 0; u < 60; ++u) f.mask.at(v, u) = Mask::kObstacle;
    f.boundary_row.assign(60, 19.0f);
    return f;
}

TEST(ContactSheet, TintsObstaclesAndDrawsTheBoundary) {
    const cv::Mat o = overlay_truth(fake_frame());
    EXPECT_EQ(o.at<cv::Vec3b>(5, 5), cv::Vec3b(50, 50, 178));
    EXPECT_EQ(o.at<cv::Vec3b>(19, 5), cv::Vec3b(0, 255, 0));
    EXPECT_EQ(o.at<cv::Vec3b>(30, 5), cv::Vec3b(100, 100, 100));
}

TEST(ContactSheet, GridSize) {
    const std::vector<RenderedFrame> frames(3, fake_frame());
    const cv::Mat sheet = contact_sheet(frames, 2, 0.5);
    // 2 columns of (image + overlay), 2 rows, 4 px gaps.
    EXPECT_EQ(sheet.cols, 2 * (2 * 30 + 4 + 4) + 4);
    EXPECT_EQ(sheet.rows, 2 * (20 + 4) + 4);
    EXPECT_THROW(contact_sheet({}, 2, 0.5), std::invalid_argument);
}

TEST(ContactSheet, CaptionsGoOnADarkStripAtTheTilesBottomLeft) {
    RenderedFrame big;
    big.image = cv::Mat(80, 240, CV_8UC3, cv::Scalar(100, 100, 100));
    big.mask = Mask(240, 80, Mask::kTraversable);
    big.boundary_row.assign(240, 10.0f);
    const std::vector<RenderedFrame> frames(2, big);
    const cv::Mat plain = contact_sheet(frames, 2, 1.0);
    const cv::Mat captioned = contact_sheet(frames, 2, 1.0, true, std::nullopt, {"frame 7, t"});
    ASSERT_EQ(plain.size(), captioned.size());
    const cv::Rect strip(4 + 2, 4 + 80 - 14, 60, 12);  // tile 0, bottom left
    cv::Mat white;
    cv::inRange(captioned(strip), cv::Scalar(200, 200, 200), cv::Scalar(255, 255, 255), white);
    EXPECT_GT(cv::countNonZero(white), 10);
    cv::inRange(plain(strip), cv::Scalar(200, 200, 200), cv::Scalar(255, 255, 255), white);
    EXPECT_EQ(cv::countNonZero(white), 0);
    // Tile 1 has no caption: it is drawn as without captions.
    const cv::Rect tile1(4 + 488, 4, 484, 80);
    EXPECT_EQ(cv::norm(plain(tile1), captioned(tile1), cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace monoscan::sim
