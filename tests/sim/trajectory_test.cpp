#include "sim/trajectory.hpp"

#include <gtest/gtest.h>

#include "test_world.hpp"

namespace monoscan::sim {
namespace {

TEST(Waypoints, VisitsEveryPointAtTheConfiguredSpeed) {
    const std::vector<Eigen::Vector2d> pts = {{0, 0}, {2, 0}, {2, 1}};
    TrajectoryConfig c;
    const auto poses = waypoint_trajectory(pts, c, 400);
    ASSERT_EQ(poses.size(), 400u);
    EXPECT_DOUBLE_EQ(poses[0].x, 0.0);
    EXPECT_DOUBLE_EQ(poses[0].theta, 0.0);
    std::vector<bool> seen(pts.size(), false);
    seen[0] = true;  // the start
    for (std::size_t i = 1; i < poses.size(); ++i) {
        const double step = std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
        EXPECT_LE(step, c.speed_mps / c.rate_hz + 1e-9);
        EXPECT_LE(std::abs(normalize_angle(poses[i].theta - poses[i - 1].theta)),
                  c.turn_rate_rps / c.rate_hz + 1e-9);
        for (std::size_t k = 0; k < pts.size(); ++k)
            if (std::hypot(poses[i].x - pts[k].x(), poses[i].y - pts[k].y()) < 1e-9) seen[k] = true;
    }
    for (std::size_t k = 0; k < pts.size(); ++k) EXPECT_TRUE(seen[k]) << k;
    EXPECT_THROW(waypoint_trajectory({{1, 1}}, c, 10), std::invalid_argument);
    EXPECT_THROW(waypoint_trajectory(pts, c, 0), std::invalid_argument);
}

TEST(Wander, NeverCollidesAndCoversGround) {
    const Scene scene(testing::small_room());
    TrajectoryConfig c;
    const auto poses = wander_trajectory(scene, Pose2(1.0, 1.0, 0.3), c, 1500, 9);
    ASSERT_EQ(poses.size(), 1500u);
    double length = 0.0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        EXPECT_FALSE(
            scene.in_collision({poses[i].x, poses[i].y}, c.robot_radius_m - 1e-9, c.robot_height_m))
            << i;
        if (i > 0) length += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
    }
    EXPECT_GT(length, 10.0);
    const auto again = wander_trajectory(scene, Pose2(1.0, 1.0, 0.3), c, 1500, 9);
    EXPECT_EQ(again.back().x, poses.back().x);
    EXPECT_THROW(wander_trajectory(scene, Pose2(3.0, 2.5, 0.0), c, 10, 1), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::sim
