#include "camera/mount.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "camera/floor_projection.hpp"
#include "core/units.hpp"
#include "synthetic.hpp"

namespace monoscan::camera {
namespace {

CameraModel webcam_on_robot() {
    CameraModel cam;
    cam.width = 640, cam.height = 480;
    cam.fx = 530, cam.fy = 528, cam.cx = 322, cam.cy = 241;
    cam.distortion = {-0.15, 0.04, 0.0008, -0.0004, 0.0};
    cam.mounting.height_m = 0.55;
    cam.mounting.pitch_rad = 22 * kDeg;
    cam.mounting.roll_rad = 2.5 * kDeg;
    return cam;
}

TEST(MountFromBoard, RecoversHeightPitchRollFromARenderedBoard) {
    const CameraModel truth = webcam_on_robot();
    const cv::Mat image = test::render_floor_board(truth, 9, 6, 0.05, 0.75, -0.22, 0.1);
    CameraModel guess = truth;
    guess.mounting = {};
    const BoardMounting m = mount_from_board_image(image, {9, 6, 0.05}, guess);
    ASSERT_TRUE(m.ok) << m.reason;
    EXPECT_NEAR(m.mounting.height_m, truth.mounting.height_m, 0.01);
    EXPECT_NEAR(m.mounting.pitch_rad, truth.mounting.pitch_rad, 0.3 * kDeg);
    EXPECT_NEAR(m.mounting.roll_rad, truth.mounting.roll_rad, 0.3 * kDeg);
    EXPECT_LT(m.rms_px, 0.5);
}

TEST(MountFromBoard, BadInput) {
    const CameraModel cam = webcam_on_robot();
    EXPECT_FALSE(
        mount_from_board_image(cv::Mat(480, 640, CV_8UC1, cv::Scalar(90)), {9, 6, 0.06}, cam).ok);
    EXPECT_FALSE(mount_from_board_corners({{1, 2}, {3, 4}}, {9, 6, 0.06}, cam).ok);
}

TEST(MountFromPairs, FivePairsGiveRangeWithinOnePercentToFiveMetres) {
    const CameraModel truth = webcam_on_robot();
    std::mt19937 rng(11);
    std::normal_distribution<double> row_noise(0.0, 0.25);
    std::vector<std::pair<double, double>> pairs;
    for (double d : {0.9, 1.4, 2.1, 3.2, 4.6}) {
        const auto px = floor_to_pixel(truth, {d, 0.0});
        ASSERT_TRUE(px);
        pairs.emplace_back(px->y() + row_noise(rng), d);
    }
    CameraModel guess = truth;
    guess.mounting.height_m = 1.0, guess.mounting.pitch_rad = 0.0;
    const PairsMounting m = mount_from_row_distances(pairs, guess, truth.cx);
    ASSERT_TRUE(m.ok) << m.reason;
    EXPECT_NEAR(m.mounting.height_m, truth.mounting.height_m, 0.02);
    EXPECT_NEAR(m.mounting.pitch_rad, truth.mounting.pitch_rad, 0.5 * kDeg);
    ASSERT_TRUE(m.empirical.ok);
    CameraModel fitted = guess;
    fitted.mounting = m.mounting;
    for (double d = 1.0; d <= 5.0; d += 0.25) {
        const auto px = floor_to_pixel(truth, {d, 0.0});
        EXPECT_NEAR(range_from_row(m.empirical, px->y()), d, 0.01 * d) << d;
        EXPECT_NEAR(floor_range(fitted, {truth.cx, px->y()}), d, 0.01 * d) << d;
    }
    EXPECT_EQ(m.residuals_m.size(), 5u);
}

TEST(MountFromPairs, DegeneratePairsFail) {
    const CameraModel cam = webcam_on_robot();
    EXPECT_FALSE(mount_from_row_distances({{300, 1}, {320, 0.9}, {340, 0.8}}, cam, cam.cx).ok);
    const PairsMounting one_row =
        mount_from_row_distances({{300, 1}, {300, 2}, {300, 3}, {300, 4}, {300, 5}}, cam, cam.cx);
    EXPECT_FALSE(one_row.ok);
    EXPECT_NE(one_row.reason.find("degenerate"), std::string::npos) << one_row.reason;
}

}  // namespace
}  // namespace monoscan::camera
