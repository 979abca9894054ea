#include "camera/undistort.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "camera/floor_projection.hpp"
#include "camera/ipm.hpp"
#include "core/units.hpp"

namespace monoscan::camera {
namespace {

CameraModel rolled_camera() {
    CameraModel cam;
    cam.fx = 530, cam.fy = 528, cam.cx = 322, cam.cy = 241;
    cam.distortion = {-0.2, 0.05, 0.001, -0.0005, 0.0};
    cam.mounting.height_m = 0.4;
    cam.mounting.pitch_rad = 12 * kDeg;
    cam.mounting.roll_rad = 4 * kDeg;
    return cam;
}

TEST(Undistorter, RectifiedCameraSeesTheSameFloor) {
    for (bool correct_roll : {false, true}) {
        const CameraModel raw = rolled_camera();
        const Undistorter u(raw, correct_roll);
        const CameraModel& rect = u.rectified_camera();
        EXPECT_FALSE(rect.has_distortion());
        EXPECT_EQ(rect.mounting.roll_rad, correct_roll ? 0.0 : raw.mounting.roll_rad);
        for (double v : {300.0, 380.0, 470.0})
            for (double c : {20.0, 320.0, 600.0}) {
                const auto a = pixel_to_floor(raw, {c, v});
                const auto b = pixel_to_floor(rect, u.rectify_point({c, v}));
                ASSERT_TRUE(a && b);
                EXPECT_LT((*a - *b).norm(), 1e-6 * (1 + a->norm()));
            }
    }
}

TEST(Undistorter, RollCorrectionLevelsTheHorizon) {
    const Undistorter u(rolled_camera(), true);
    const CameraModel& rect = u.rectified_camera();
    EXPECT_NEAR(*horizon_row(rect, 0.0), *horizon_row(rect, 639.0), 1e-6);
    const CameraModel raw = rolled_camera();
    EXPECT_GT(std::abs(*horizon_row(raw, 0.0) - *horizon_row(raw, 639.0)), 20.0);
}

TEST(Undistorter, RemapMovesAPointWhereRectifyPointSays) {
    const CameraModel raw = rolled_camera();
    const Undistorter u(raw, true);
    cv::Mat image(raw.height, raw.width, CV_8UC1, cv::Scalar(0));
    const Eigen::Vector2d p(560, 420);  // near a corner, where distortion is strong
    cv::circle(image, cv::Point(560, 420), 2, cv::Scalar(255), -1);
    cv::Mat out;
    u.apply(image, out);
    const cv::Moments m = cv::moments(out, false);
    const Eigen::Vector2d expected = u.rectify_point(p);
    EXPECT_NEAR(m.m10 / m.m00, expected.x(), 0.5);
    EXPECT_NEAR(m.m01 / m.m00, expected.y(), 0.5);
}

}  // namespace
}  // namespace monoscan::camera
