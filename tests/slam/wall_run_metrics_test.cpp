#include "slam/wall_run_metrics.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace monoscan::slam {
namespace {

constexpr double kDegT = std::numbers::pi / 180.0;

TEST(TrajectoryError, ZeroForTheSameAndKnownForAnOffset) {
    const std::vector<Pose2> ref = {{0, 0, 0}, {1, 0, 0.1}, {2, 1, 0.2}};
    const TrajectoryError same = trajectory_error(ref, ref);
    EXPECT_EQ(same.ate_rmse_m, 0.0);
    EXPECT_EQ(same.heading_mean_deg, 0.0);
    std::vector<Pose2> moved = ref;
    for (auto& p : moved) p.x += 0.3, p.theta += 2 * kDegT;
    const TrajectoryError e = trajectory_error(moved, ref);
    EXPECT_NEAR(e.ate_rmse_m, 0.3, 1e-12);
    EXPECT_NEAR(e.heading_mean_deg, 2.0, 1e-9);
    EXPECT_NEAR(e.final_position_m, 0.3, 1e-12);
    EXPECT_THROW(trajectory_error(ref, {}), std::invalid_argument);
}

TEST(AnchorTrajectory, PutsTheFirstPoseOnTheReferenceAndKeepsTheSteps) {
    const std::vector<Pose2> odom = {{5, 5, 1.0}, {6, 5, 1.2}, {6, 7, 2.0}};
    const Pose2 start(1, 2, -0.5);
    const auto a = anchor_trajectory(odom, start);
    EXPECT_NEAR(a[0].x, 1, 1e-12);
    EXPECT_NEAR(a[0].theta, -0.5, 1e-12);
    for (std::size_t k = 1; k < odom.size(); ++k) {
        const Pose2 d0 = odom[k - 1].between(odom[k]), d1 = a[k - 1].between(a[k]);
        EXPECT_NEAR(d0.x, d1.x, 1e-9);
        EXPECT_NEAR(d0.y, d1.y, 1e-9);
        EXPECT_NEAR(d0.theta, d1.theta, 1e-9);
    }
}

TEST(MappedWallDirection, MeasuresTheWallAsTheSegmentsDrawIt) {
    // A 45 degree wall from (0, 0) to (2, 2), seen from the origin turned by 10 deg, mapped
    // with a pose whose heading is 1 deg too large.
    const Pose2 truth(0, 0, 10 * kDegT), estimate(0, 0, 11 * kDegT);
    segment::WallSegment s;
    s.a = truth.inverse() * Eigen::Vector2d(0.5, 0.5);
    s.b = truth.inverse() * Eigen::Vector2d(1.5, 1.5);
    const auto dir = mapped_wall_direction({estimate}, {{s}}, {0, 0}, {2, 2}, 0.5);
    ASSERT_TRUE(dir.has_value());
    EXPECT_NEAR(*dir, 46 * kDegT, 1e-6);
    EXPECT_FALSE(mapped_wall_direction({estimate}, {{s}}, {5, 0}, {7, 2}, 0.5).has_value());
}

}  // namespace
}  // namespace monoscan::slam
