#include "camera/floor_from_depth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <opencv2/imgcodecs.hpp>

#include "synthetic.hpp"

namespace monoscan::camera {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

CameraModel tilted_camera() {
    CameraModel cam;
    cam.width = 320, cam.height = 240;
    cam.fx = cam.fy = 260.0, cam.cx = 159.5, cam.cy = 119.5;
    cam.distortion = {-0.12, 0.03, 0.001, -0.0005, 0.0};
    cam.mounting.height_m = 0.42;
    cam.mounting.pitch_rad = 17.0 * kDeg;
    cam.mounting.roll_rad = -3.0 * kDeg;
    return cam;
}

TEST(FloorFromDepth, RecoversKnownMountingFromNoisyDepth) {
    const CameraModel truth = tilted_camera();
    const cv::Mat depth = test::render_depth(truth, 1.0 / 5000, 0.004, 3.0, 0.5);
    CameraModel intrinsics = truth;
    intrinsics.mounting = {};
    const FloorPlaneFit fit = fit_floor_plane(depth, 1.0 / 5000, intrinsics);
    ASSERT_TRUE(fit.ok()) << fit.reason;
    EXPECT_NEAR(fit.mounting.height_m, truth.mounting.height_m, 0.01);
    EXPECT_NEAR(fit.mounting.pitch_rad, truth.mounting.pitch_rad, 0.2 * kDeg);
    EXPECT_NEAR(fit.mounting.roll_rad, truth.mounting.roll_rad, 0.2 * kDeg);
    EXPECT_NEAR(fit.offset_m, fit.mounting.height_m, 1e-12);
    EXPECT_LT(fit.rms_m, 0.006);
    EXPECT_GT(fit.inliers, 1000);
}

TEST(FloorFromDepth, DeterministicForTheSameSeed) {
    const CameraModel cam = tilted_camera();
    const cv::Mat depth = test::render_depth(cam, 1.0 / 1000, 0.01, 2.5, 0.4);
    const FloorPlaneFit a = fit_floor_plane(depth, 1.0 / 1000, cam);
    const FloorPlaneFit b = fit_floor_plane(depth, 1.0 / 1000, cam);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a.inliers, b.inliers);
    EXPECT_EQ(a.mounting.pitch_rad, b.mounting.pitch_rad);
}

TEST(FloorFromDepth, PicksTheFloorBelowALargeTableTop) {
    // A camera looking down at a big box top (a table) that fills much of the view: the table
    // top is floor-like but higher; the lower plane is the floor.
    CameraModel cam = tilted_camera();
    cam.mounting.height_m = 1.2;
    cam.mounting.pitch_rad = 35 * kDeg;
    const cv::Mat depth = test::render_depth(cam, 1.0 / 5000, 0.002, 4.0, 0.7);
    const FloorPlaneFit fit = fit_floor_plane(depth, 1.0 / 5000, cam);
    ASSERT_TRUE(fit.ok()) << fit.reason;
    EXPECT_NEAR(fit.mounting.height_m, 1.2, 0.01);
}

TEST(FloorFromDepth, NoFloorInAWallOnlyImage) {
    CameraModel cam = tilted_camera();
    cam.mounting.pitch_rad = -20 * kDeg;  // looking up: only the wall is seen
    const cv::Mat depth = test::render_depth(cam, 1.0 / 1000, 0.003, 2.0);
    const FloorPlaneFit fit = fit_floor_plane(depth, 1.0 / 1000, cam);
    EXPECT_EQ(fit.status, FloorFitStatus::kNoFloor);
    EXPECT_FALSE(fit.reason.empty());
}

TEST(FloorFromDepth, EmptyDepthHasTooFewPoints) {
    const CameraModel cam = tilted_camera();
    const cv::Mat depth(cam.height, cam.width, CV_16UC1, cv::Scalar(0));
    const FloorPlaneFit fit = fit_floor_plane(depth, 1.0 / 1000, cam);
    EXPECT_EQ(fit.status, FloorFitStatus::kTooFewPoints);
}

TEST(FloorFromDepth, RejectsBadInput) {
    const CameraModel cam = tilted_camera();
    EXPECT_THROW(fit_floor_plane(cv::Mat(cam.height, cam.width, CV_8UC1), 0.001, cam),
                 std::invalid_argument);
    EXPECT_THROW(fit_floor_plane(cv::Mat(10, 10, CV_16UC1), 0.001, cam), std::invalid_argument);
    EXPECT_THROW(fit_floor_plane(cv::Mat(cam.height, cam.width, CV_16UC1), 0.0, cam),
                 std::invalid_argument);
    FloorFitConfig bad;
    bad.max_tilt_deg = 95;
    EXPECT_THROW(
        fit_floor_plane(cv::Mat(cam.height, cam.width, CV_16UC1, cv::Scalar(0)), 0.001, cam, bad),
        std::invalid_argument);
}

TEST(FloorFromDepth, MountingFromPlaneInvertsTheConvention) {
    CameraModel cam;
    cam.mounting.height_m = 0.7, cam.mounting.pitch_rad = 0.3, cam.mounting.roll_rad = -0.1;
    // The robot's up, seen in the camera frame.
    const Eigen::Vector3d up = cam.T_robot_camera().linear().transpose() * Eigen::Vector3d::UnitZ();
    const CameraMounting m = mounting_from_floor_plane(up, 0.7);
    EXPECT_NEAR(m.height_m, 0.7, 1e-12);
    EXPECT_NEAR(m.pitch_rad, 0.3, 1e-12);
    EXPECT_NEAR(m.roll_rad, -0.1, 1e-12);
}

TEST(FloorMaskFromDepth, LabelsFloorObstacleAndUnknown) {
    CameraModel cam = tilted_camera();
    cam.mounting.pitch_rad = 5 * kDeg;  // sees floor, the box and the wall
    const cv::Mat depth = test::render_depth(cam, 1.0 / 1000, 0.0, 3.0, 0.4);
    const Mask mask = floor_mask_from_depth(depth, 1.0 / 1000, cam, 0.02);
    ASSERT_EQ(mask.width, cam.width);
    ASSERT_EQ(mask.height, cam.height);
    // The bottom centre sees the floor, the image centre column just above the horizon sees
    // the wall, and a pixel on the box's face is an obstacle.
    EXPECT_EQ(mask.at(cam.height - 1, cam.width / 2), Mask::kTraversable);
    EXPECT_EQ(mask.at(10, cam.width / 2), Mask::kObstacle);
    int floor = 0, obstacle = 0;
    for (auto l : mask.data) floor += l == Mask::kTraversable, obstacle += l == Mask::kObstacle;
    EXPECT_GT(floor, 1000);
    EXPECT_GT(obstacle, 1000);
    cv::Mat holed = depth.clone();
    holed.at<std::uint16_t>(200, 100) = 0;
    EXPECT_EQ(floor_mask_from_depth(holed, 1.0 / 1000, cam, 0.02).at(200, 100), Mask::kUnknown);
}

// Real Kinect frames of one rig: both must yield a floor and agree on the mounting. The frames
// come from a hand-held sequence, so their orientations differ a little for real: each frame's
// estimate is stable to about 0.2 degrees across fit settings, and they differ by 1.4 degrees
// in pitch and 1.2 in roll; the height agrees within 2 cm.
TEST(FloorFromDepth, TumDeskFramesAgree) {
    const std::filesystem::path dir = std::filesystem::path(MONOSCAN_SHARED_DATA) / "rgbd/tum-desk";
    if (!std::filesystem::exists(dir / "1_depth.png")) GTEST_SKIP() << "no " << dir;
    CameraModel tum;
    tum.fx = 520.9, tum.fy = 521.0, tum.cx = 325.1, tum.cy = 249.7;
    FloorPlaneFit fits[2];
    for (int i = 0; i < 2; ++i) {
        const cv::Mat depth = cv::imread((dir / (std::to_string(i + 1) + "_depth.png")).string(),
                                         cv::IMREAD_UNCHANGED);
        ASSERT_FALSE(depth.empty());
        fits[i] = fit_floor_plane(depth, 1.0 / 5000, tum);
        ASSERT_TRUE(fits[i].ok()) << fits[i].reason;
        RecordProperty("height_" + std::to_string(i + 1),
                       std::to_string(fits[i].mounting.height_m));
    }
    EXPECT_NEAR(fits[0].mounting.height_m, fits[1].mounting.height_m, 0.02);
    EXPECT_NEAR(fits[0].mounting.pitch_rad, fits[1].mounting.pitch_rad, 2.0 * kDeg);
    EXPECT_NEAR(fits[0].mounting.roll_rad, fits[1].mounting.roll_rad, 2.0 * kDeg);
    std::printf(
        "tum-desk mounting: frame 1 h=%.3f m pitch=%.2f roll=%.2f deg; frame 2 h=%.3f m "
        "pitch=%.2f roll=%.2f deg\n",
        fits[0].mounting.height_m, fits[0].mounting.pitch_rad / kDeg,
        fits[0].mounting.roll_rad / kDeg, fits[1].mounting.height_m,
        fits[1].mounting.pitch_rad / kDeg, fits[1].mounting.roll_rad / kDeg);
}

}  // namespace
}  // namespace monoscan::camera
