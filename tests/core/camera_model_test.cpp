#include "core/camera_model.hpp"
#include "core/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace monoscan {
namespace {

TEST(CameraModel, LevelCameraLooksAlongRobotX) {
    CameraModel cam;
    const Eigen::Isometry3d T = cam.T_robot_camera();
    const Eigen::Vector3d forward = T.linear() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d right = T.linear() * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d down = T.linear() * Eigen::Vector3d::UnitY();
    EXPECT_LT((forward - Eigen::Vector3d::UnitX()).norm(), 1e-12);
    EXPECT_LT((right + Eigen::Vector3d::UnitY()).norm(), 1e-12);
    EXPECT_LT((down + Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(T.translation().z(), cam.mounting.height_m);
}

TEST(CameraModel, PositivePitchLooksDownPositiveYawLooksLeft) {
    CameraModel cam;
    cam.mounting.pitch_rad = 20 * kDeg;
    const Eigen::Vector3d forward = cam.T_robot_camera().linear() * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(forward.z(), -std::sin(20 * kDeg), 1e-12);
    cam.mounting.pitch_rad = 0;
    cam.mounting.yaw_rad = 30 * kDeg;
    const Eigen::Vector3d f2 = cam.T_robot_camera().linear() * Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(f2.y(), std::sin(30 * kDeg), 1e-12);
}

TEST(CameraModel, ProjectRayRoundTripWithDistortion) {
    CameraModel cam;
    cam.distortion = {-0.28, 0.09, 0.001, -0.0005, -0.01};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 200; ++i) {
        const Eigen::Vector2d px(u(rng) * cam.width, u(rng) * cam.height);
        const Eigen::Vector3d ray = cam.ray(px);
        const auto back = cam.project(ray * 3.0);
        ASSERT_TRUE(back.has_value());
        EXPECT_LT((*back - px).norm(), 1e-6) << px.transpose();
    }
}

TEST(CameraModel, ProjectRejectsPointsBehind) {
    CameraModel cam;
    EXPECT_FALSE(cam.project({0, 0, -1}).has_value());
    const auto centre = cam.project({0, 0, 2});
    ASSERT_TRUE(centre.has_value());
    EXPECT_DOUBLE_EQ(centre->x(), cam.cx);
}

TEST(CameraModel, ValidateNamesTheField) {
    CameraModel cam;
    EXPECT_NO_THROW(cam.validate());
    cam.mounting.height_m = -0.1;
    try {
        cam.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("height"), std::string::npos);
    }
}

}  // namespace
}  // namespace monoscan
