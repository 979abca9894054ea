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

}  // namespace
}  // namespace monoscan::sim
