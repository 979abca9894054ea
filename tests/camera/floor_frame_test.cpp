#include "camera/floor_frame.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/camera_model.hpp"

namespace monoscan::camera {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = t;
    return T;
}

Eigen::Matrix3d about_z(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

TEST(PoseAt, InterpolatesBetweenTheTwoPosesAroundTheStamp) {
    const std::vector<StampedPose3> traj = {
        {10.0, pose(about_z(0.0), {0, 0, 0})},
        {10.1, pose(about_z(kPi / 2), {1, 2, 0})},
        {11.0, pose(about_z(kPi / 2), {1, 2, 0})},  // 0.9 s later: a gap in the tracking
    };
    const auto mid = pose_at(traj, 10.05, 0.2);
    ASSERT_TRUE(mid);
    EXPECT_TRUE(mid->translation().isApprox(Eigen::Vector3d(0.5, 1.0, 0), 1e-12));
    EXPECT_TRUE(mid->linear().isApprox(about_z(kPi / 4), 1e-12));  // slerp: half the turn
    const auto exact = pose_at(traj, 10.1, 0.2);
    ASSERT_TRUE(exact);
    EXPECT_TRUE(exact->translation().isApprox(Eigen::Vector3d(1, 2, 0)));
    EXPECT_FALSE(pose_at(traj, 9.99, 0.2));   // before the first pose
    EXPECT_FALSE(pose_at(traj, 11.01, 0.2));  // after the last
    EXPECT_FALSE(pose_at(traj, 10.5, 0.2));   // inside the gap
    EXPECT_TRUE(pose_at(traj, 10.5, 1.0));
}

// A camera of `mounting` on a robot at `robot` in a world whose up is +z, turned by
// `world_from_z_up` (a motion-capture world with another up axis).
Eigen::Isometry3d camera_pose(const Pose2& robot, const CameraMounting& mounting,
                              const Eigen::Matrix3d& world_from_z_up) {
    CameraModel cam;
    cam.mounting = mounting;
    const Eigen::Isometry3d T_z_up_robot =
        pose(about_z(robot.theta), Eigen::Vector3d(robot.x, robot.y, 0));
    return pose(world_from_z_up, Eigen::Vector3d::Zero()) * T_z_up_robot * cam.T_robot_camera();
}

// The floor normal a depth camera of `mounting` sees, in its optical frame.
Eigen::Vector3d floor_normal(const CameraMounting& mounting) {
    CameraModel cam;
    cam.mounting = mounting;
    return cam.T_robot_camera().linear().transpose() * Eigen::Vector3d::UnitZ();
}

TEST(FloorFrame, RecoversTheRobotPosesBelowTheCameras) {
    // A y-up world (a z-up world turned by -90 deg about x), three robot poses, a camera 1.2 m
    // up, pitched down 25 deg and rolled 3 deg.
    const Eigen::Matrix3d y_up =
        Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    CameraMounting m;
    m.height_m = 1.2;
    m.pitch_rad = 25 * kPi / 180;
    m.roll_rad = 3 * kPi / 180;
    const std::vector<Pose2> robots = {{0, 0, 0}, {2.0, -1.0, 1.0}, {-0.5, 3.0, -2.5}};
    std::vector<Eigen::Isometry3d> cameras;
    std::vector<Eigen::Vector3d> normals;
    for (const Pose2& r : robots) {
        cameras.push_back(camera_pose(r, m, y_up));
        normals.push_back(floor_normal(m));
    }
    const Eigen::Vector3d up = world_up(cameras, normals);
    EXPECT_TRUE(up.isApprox(Eigen::Vector3d::UnitY(), 1e-12)) << up.transpose();
    const FloorFrame floor(up);
    // e1 is the world's x axis, which is the z-up world's x; e2 = y x x = -z = the z-up y.
    EXPECT_TRUE(floor.e1.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
    EXPECT_TRUE(floor.e2.isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
    for (std::size_t i = 0; i < robots.size(); ++i) {
        const Pose2 p = floor.robot_pose(cameras[i]);
        EXPECT_NEAR(p.x, robots[i].x, 1e-12) << i;
        EXPECT_NEAR(p.y, robots[i].y, 1e-12) << i;
        EXPECT_NEAR(p.theta, robots[i].theta, 1e-12) << i;
    }
}

TEST(FloorFrame, RefusesWhatGivesNoUp) {
    EXPECT_THROW(world_up({}, {}), std::invalid_argument);
    EXPECT_THROW(world_up({Eigen::Isometry3d::Identity()}, {}), std::invalid_argument);
    // A vertical world x axis: e1 comes from the world's y axis instead.
    const FloorFrame x_up(Eigen::Vector3d::UnitX());
    EXPECT_TRUE(x_up.e1.isApprox(Eigen::Vector3d::UnitY()));
    EXPECT_NEAR(x_up.e1.dot(x_up.up), 0.0, 1e-12);
    EXPECT_TRUE(x_up.e1.cross(x_up.e2).isApprox(x_up.up));
}

}  // namespace
}  // namespace monoscan::camera
