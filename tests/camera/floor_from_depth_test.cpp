#include "camera/floor_from_depth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/units.hpp"
#include "synthetic.hpp"

namespace monoscan::camera {
namespace {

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

// The frame's own depth, as metres, at a pixel (0 = no reading).
double depth_at(const cv::Mat& depth, cv::Point2f p) {
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) return 0.0;
    return depth.at<std::uint16_t>(y, x) / 5000.0;
}

// Rotation of frame 2's optical frame relative to frame 1's (p2 = R p1 + t), measured from the
// images alone: ORB matches, frame 1's depth makes them 3-D, PnP + RANSAC in frame 2. This is
// independent of the floor fit (it uses every surface the features lie on, mostly the desk).
cv::Matx33d relative_rotation(const cv::Mat& gray1, const cv::Mat& depth1, const cv::Mat& gray2,
                              const cv::Matx33d& k) {
    auto orb = cv::ORB::create(2000);
    std::vector<cv::KeyPoint> kp1, kp2;
    cv::Mat d1, d2;
    orb->detectAndCompute(gray1, cv::noArray(), kp1, d1);
    orb->detectAndCompute(gray2, cv::noArray(), kp2, d2);
    cv::BFMatcher matcher(cv::NORM_HAMMING, /*crossCheck=*/true);
    std::vector<cv::DMatch> matches;
    matcher.match(d1, d2, matches);
    std::vector<cv::Point3f> object;
    std::vector<cv::Point2f> image;
    for (const cv::DMatch& m : matches) {
        const cv::Point2f p1 = kp1[static_cast<std::size_t>(m.queryIdx)].pt;
        const double z = depth_at(depth1, p1);
        if (z < 0.3 || z > 4.0) continue;
        object.emplace_back(static_cast<float>((p1.x - k(0, 2)) * z / k(0, 0)),
                            static_cast<float>((p1.y - k(1, 2)) * z / k(1, 1)),
                            static_cast<float>(z));
        image.push_back(kp2[static_cast<std::size_t>(m.trainIdx)].pt);
    }
    cv::Mat rvec, tvec;
    std::vector<int> inliers;
    EXPECT_TRUE(cv::solvePnPRansac(object, image, k, cv::noArray(), rvec, tvec, false, 500, 2.0f,
                                   0.999, inliers));
    EXPECT_GT(inliers.size(), 100u) << "too few feature matches between the two frames";
    cv::Matx33d r;
    cv::Rodrigues(rvec, r);
    return r;
}

// Real Kinect frames of a hand-held sequence (TUM fr2/desk): both must yield a floor at the same
// height. Their orientations differ for real (the camera moved between them), so the check on
// the angles is that the floor normals follow the camera's rotation, measured independently
// from image features: n2 = R n1 within 0.5 degrees. Equal pitch and roll within 1 degree would
// only hold for a fixed rig.
TEST(FloorFromDepth, TumDeskFloorNormalsFollowCameraMotion) {
    const std::filesystem::path dir = std::filesystem::path(MONOSCAN_SHARED_DATA) / "rgbd/tum-desk";
    if (!std::filesystem::exists(dir / "1_depth.png")) GTEST_SKIP() << "no " << dir;
    CameraModel tum;
    tum.fx = 520.9, tum.fy = 521.0, tum.cx = 325.1, tum.cy = 249.7;
    FloorPlaneFit fits[2];
    cv::Mat depth[2], gray[2];
    for (int i = 0; i < 2; ++i) {
        const std::string n = std::to_string(i + 1);
        depth[i] = cv::imread((dir / (n + "_depth.png")).string(), cv::IMREAD_UNCHANGED);
        gray[i] = cv::imread((dir / (n + ".png")).string(), cv::IMREAD_GRAYSCALE);
        ASSERT_FALSE(depth[i].empty());
        ASSERT_FALSE(gray[i].empty());
        fits[i] = fit_floor_plane(depth[i], 1.0 / 5000, tum);
        ASSERT_TRUE(fits[i].ok()) << fits[i].reason;
    }
    EXPECT_NEAR(fits[0].mounting.height_m, fits[1].mounting.height_m, 0.02);

    const cv::Matx33d k(tum.fx, 0, tum.cx, 0, tum.fy, tum.cy, 0, 0, 1);
    const cv::Matx33d r = relative_rotation(gray[0], depth[0], gray[1], k);
    const Eigen::Vector3d n1 = fits[0].normal_camera, n2 = fits[1].normal_camera;
    const cv::Vec3d predicted = r * cv::Vec3d(n1.x(), n1.y(), n1.z());
    const double cosine = std::clamp(
        predicted[0] * n2.x() + predicted[1] * n2.y() + predicted[2] * n2.z(), -1.0, 1.0);
    const double normal_error_deg = std::acos(cosine) / kDeg;
    const double camera_rotation_deg =
        std::acos(std::clamp((cv::trace(r) - 1) / 2, -1.0, 1.0)) / kDeg;
    std::printf(
        "tum-desk mounting: frame 1 h=%.3f m pitch=%.2f roll=%.2f deg; frame 2 h=%.3f m "
        "pitch=%.2f roll=%.2f deg; camera rotated %.2f deg between the frames; floor normal of "
        "frame 2 vs frame 1's rotated by it: %.2f deg\n",
        fits[0].mounting.height_m, fits[0].mounting.pitch_rad / kDeg,
        fits[0].mounting.roll_rad / kDeg, fits[1].mounting.height_m,
        fits[1].mounting.pitch_rad / kDeg, fits[1].mounting.roll_rad / kDeg, camera_rotation_deg,
        normal_error_deg);
    EXPECT_GT(camera_rotation_deg, 1.0) << "the frames are expected to differ in orientation";
    EXPECT_LT(normal_error_deg, 0.5);
}

}  // namespace
}  // namespace monoscan::camera
