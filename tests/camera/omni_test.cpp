#include "camera/omni.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace monoscan::camera {
namespace {

TEST(OmniUnwarper, RadialLinesBecomeVerticalLinesAtTheirBearings) {
    OmniConfig cfg;
    cfg.centre_u_px = 200, cfg.centre_v_px = 190;
    cfg.inner_radius_px = 30, cfg.outer_radius_px = 170;
    cfg.columns = 360;
    cv::Mat omni(400, 400, CV_8UC1, cv::Scalar(0));
    const double bearings_deg[] = {10.0, 100.0, 225.0, 300.0};
    for (double b : bearings_deg) {
        const double t = b * std::numbers::pi / 180.0;
        const cv::Point2d dir(std::cos(t), -std::sin(t));  // image v grows downward
        const cv::Point2d c(cfg.centre_u_px, cfg.centre_v_px);
        auto fixed = [](cv::Point2d p) {  // 4 fractional bits: sub-pixel end points
            return cv::Point(static_cast<int>(std::lround(p.x * 16)),
                             static_cast<int>(std::lround(p.y * 16)));
        };
        cv::line(omni, fixed(c + 20 * dir), fixed(c + 180 * dir), cv::Scalar(255), 3, cv::LINE_AA,
                 4);
    }
    const OmniUnwarper unwarp(cfg);
    cv::Mat pano;
    unwarp.apply(omni, pano);
    ASSERT_EQ(pano.cols, 360);
    ASSERT_EQ(pano.rows, 140);
    for (double b : bearings_deg) {
        const int expected =
            static_cast<int>(std::lround(unwarp.column_of_bearing(b * std::numbers::pi / 180)));
        EXPECT_EQ(expected, static_cast<int>(b));
        // In every row the line's brightness centroid sits at its column: the line is vertical.
        for (int r = 0; r < pano.rows; r += 10) {
            double sum = 0, weighted = 0;
            for (int c = expected - 10; c <= expected + 10; ++c) {
                const double w = pano.at<std::uint8_t>(r, (c + 360) % 360);
                sum += w, weighted += w * c;
            }
            ASSERT_GT(sum, 0.0) << "bearing " << b << " row " << r;
            EXPECT_NEAR(weighted / sum, expected, 0.5) << "bearing " << b << " row " << r;
        }
    }
    EXPECT_NEAR(unwarp.radius_of_row(0), 170.0, 1e-12);
    EXPECT_NEAR(unwarp.radius_of_row(pano.rows - 1), 30.0, 1e-12);
    EXPECT_NEAR(unwarp.bearing_of_column(unwarp.column_of_bearing(-1.0)),
                2 * std::numbers::pi - 1.0, 1e-12);
}

TEST(OmniUnwarper, RejectsBadRadii) {
    OmniConfig cfg;
    cfg.outer_radius_px = cfg.inner_radius_px;
    EXPECT_THROW(OmniUnwarper{cfg}, std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::camera
