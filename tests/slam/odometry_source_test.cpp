#include "slam/odometry_source.hpp"

#include <numbers>

#include <gtest/gtest.h>

namespace monoscan::slam {
namespace {

TEST(InterpolatePoses, LinearBetweenStampsHeadingOnTheShortArc) {
    const std::vector<double> stamps = {1.0, 2.0, 3.0};
    const std::vector<Pose2> poses = {Pose2(0, 0, 3.0), Pose2(1, 2, -3.0), Pose2(3, 2, 0)};
    const auto out = interpolate_poses(stamps, poses, {0.5, 1.5, 2.25, 9.0});
    ASSERT_EQ(out.size(), 4u);
    EXPECT_DOUBLE_EQ(out[0].x, 0.0);  // before the stream: the first pose
    EXPECT_DOUBLE_EQ(out[1].x, 0.5);
    EXPECT_DOUBLE_EQ(out[1].y, 1.0);
    // 3.0 -> -3.0 the short way, through pi.
    EXPECT_NEAR(std::abs(out[1].theta), std::numbers::pi, 0.01);
    EXPECT_DOUBLE_EQ(out[2].x, 1.5);
    EXPECT_DOUBLE_EQ(out[3].x, 3.0);  // after: the last
    EXPECT_THROW(interpolate_poses({}, {}, {1.0}), std::invalid_argument);
    EXPECT_THROW(interpolate_poses({2.0, 1.0}, {Pose2(), Pose2()}, {1.0}), std::invalid_argument);
}

TEST(PosesMove, AllZeroOdometryDoesNotMove) {
    EXPECT_FALSE(poses_move({Pose2(), Pose2(), Pose2()}));
    EXPECT_TRUE(poses_move({Pose2(), Pose2(0, 0, 0.1)}));
}

}  // namespace
}  // namespace monoscan::slam
