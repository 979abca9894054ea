#include "sim/trajectory.hpp"

#include <gtest/gtest.h>

#include "io/world_yaml.hpp"
#include "sim/builtin_worlds.hpp"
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

TEST(Wander, RefusesAStartTooCloseToAnObstacleAndNamesIt) {
    const Scene scene(testing::small_room());
    try {
        // 0.1 m from the box boxes[0] (centre (3, 2.5), 0.6 x 0.4): closer than the 0.2 m radius.
        wander_trajectory(scene, Pose2(3.4, 2.5, 0.0), TrajectoryConfig{}, 10, 1);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("boxes[0]"), std::string::npos) << e.what();
    }
    // A table top is above the robot: standing under its edge is allowed.
    EXPECT_NO_THROW(wander_trajectory(scene, Pose2(2.0, 3.6, 0.0), TrajectoryConfig{}, 10, 1));
}

TEST(Wander, RunsInEveryBuiltinWorldFromItsStartKeepingClearance) {
    // The ground truth (Scene) says how far every pose is from the nearest obstacle the robot
    // could hit: never closer than its radius, and the robot gets somewhere.
    const TrajectoryConfig c;
    for (const auto& name : builtin_world_names()) {
        const Scene scene(io::load_world(name));
        const Pose2 start = scene.world().start;
        const auto poses = wander_trajectory(scene, start, c, 300, 1);
        ASSERT_EQ(poses.size(), 300u) << name;
        double length = 0.0, farthest = 0.0;
        for (std::size_t i = 0; i < poses.size(); ++i) {
            const Eigen::Vector2d p(poses[i].x, poses[i].y);
            ASSERT_GE(scene.distance_to_obstacle(p, c.robot_height_m), c.robot_radius_m)
                << name << " pose " << i;
            if (i > 0)
                length += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
            farthest = std::max(farthest, std::hypot(p.x() - start.x, p.y() - start.y));
        }
        EXPECT_GT(length, 3.0) << name;
        EXPECT_GT(farthest, 1.0) << name;
    }
}

}  // namespace
}  // namespace monoscan::sim
