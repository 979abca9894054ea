#include "planning/avoidance.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

namespace monoscan::planning {
namespace {

RangeScan camera_scan(float fill) {  // 61 beams over 60 degrees
    RangeScan s;
    s.angle_min = -std::numbers::pi / 6;
    s.angle_increment = std::numbers::pi / 180;
    s.range_min = 0.1;
    s.range_max = 4.0;
    s.ranges.assign(61, fill);
    return s;
}

TEST(Avoidance, ClearPathDrivesFullSpeedTowardsGoal) {
    const PlanningConfig c;
    const auto cmd = avoid_obstacles(camera_scan(std::numeric_limits<float>::infinity()), c, 0.2);
    EXPECT_DOUBLE_EQ(cmd.linear_mps, c.max_speed_mps);
    EXPECT_NEAR(cmd.angular_rps, 0.2 * c.goal_gain, 1e-12);
    EXPECT_FALSE(cmd.blocked);
}

TEST(Avoidance, ObstacleAheadStopsAndTurnsToTheFreerSide) {
    const PlanningConfig c;
    RangeScan s = camera_scan(std::numeric_limits<float>::infinity());
    for (int i = 25; i <= 40; ++i) s.ranges[i] = 0.3f;  // wall ahead, reaching to the left
    for (int i = 41; i < 61; ++i) s.ranges[i] = 0.5f;
    const auto cmd = avoid_obstacles(s, c);
    EXPECT_TRUE(cmd.blocked);
    EXPECT_EQ(cmd.linear_mps, 0.0);
    EXPECT_LT(cmd.angular_rps, 0.0);  // right has more room
}

TEST(Avoidance, SideObstacleSlowsNothingButSteersAway) {
    const PlanningConfig c;
    RangeScan s = camera_scan(std::numeric_limits<float>::infinity());
    s.ranges[60] = 0.8f;  // 30 degrees to the left, outside the corridor (y = 0.4 m)
    const auto cmd = avoid_obstacles(s, c);
    EXPECT_DOUBLE_EQ(cmd.linear_mps, c.max_speed_mps);
    EXPECT_LT(cmd.angular_rps, 0.0);
    RangeScan near = camera_scan(std::numeric_limits<float>::infinity());
    near.ranges[30] = 0.8f;  // straight ahead between stop and slow distance
    const auto slow = avoid_obstacles(near, c);
    EXPECT_GT(slow.linear_mps, 0.0);
    EXPECT_LT(slow.linear_mps, c.max_speed_mps);
}

TEST(Avoidance, NaNBeamsAreIgnoredAndBadScansThrow) {
    const PlanningConfig c;
    const auto cmd = avoid_obstacles(camera_scan(std::numeric_limits<float>::quiet_NaN()), c);
    EXPECT_FALSE(cmd.blocked);
    RangeScan bad = camera_scan(1.0f);
    bad.range_max = 0.0;
    EXPECT_THROW(avoid_obstacles(bad, c), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::planning
