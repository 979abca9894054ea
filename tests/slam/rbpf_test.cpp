#include "slam/rbpf.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "localization/odometry_noise.hpp"
#include "localization/trajectory_error.hpp"
#include "slam_world.hpp"

namespace monoscan::slam {
namespace {

struct LoopRun {
    std::vector<Pose2> truth, odometry, estimate;
};

LoopRun run_loop(int particles, std::uint64_t seed) {
    LoopRun r;
    r.truth = testing::make_loop();
    // Twice the benchmark's noise, so that odometry alone is visibly off.
    r.odometry = localization::noisy_odometry_rtr(
        r.truth, localization::RtrOdometryNoise{0.04, 0.02, 0.04, 0.01}, 7);
    RbpfConfig config;
    config.particles = particles;
    config.seed = seed;
    GridSlam slam(config);
    const auto world = testing::make_world();
    for (std::size_t i = 0; i < r.truth.size(); ++i)
        slam.update(r.odometry[i], testing::cast(world, r.truth[i]));
    r.estimate = slam.trajectory(slam.best_particle());
    return r;
}

TEST(GridSlam, FollowsTheLoopInATinyWorld) {
    const LoopRun r = run_loop(10, 1);
    ASSERT_EQ(r.estimate.size(), r.truth.size());
    const double slam = localization::absolute_trajectory_error(r.estimate, r.truth).rmse_m;
    const double odom = localization::absolute_trajectory_error(r.odometry, r.truth).rmse_m;
    EXPECT_LT(slam, 0.03);
    EXPECT_GT(odom, 3 * slam);
    // The expected poses: each, after the alignment, within 8 cm and 1.7 degrees of the truth
    // (exact scans; what is left comes from the proposal's sampling noise on each step).
    const Pose2 T =
        localization::absolute_trajectory_error(r.estimate, r.truth).T_reference_estimate;
    for (std::size_t i = 0; i < r.truth.size(); ++i) {
        const Pose2 e = T * r.estimate[i];
        EXPECT_LT(std::hypot(e.x - r.truth[i].x, e.y - r.truth[i].y), 0.08) << "pose " << i;
        EXPECT_LT(std::abs(normalize_angle(e.theta - r.truth[i].theta)), 0.03) << "pose " << i;
    }
}

TEST(GridSlam, SameSeedSameRunOtherSeedOtherRun) {
    const LoopRun a = run_loop(6, 3), b = run_loop(6, 3), c = run_loop(6, 4);
    ASSERT_EQ(a.estimate.size(), b.estimate.size());
    bool differs = false;
    for (std::size_t i = 0; i < a.estimate.size(); ++i) {
        EXPECT_EQ(a.estimate[i].x, b.estimate[i].x);
        EXPECT_EQ(a.estimate[i].y, b.estimate[i].y);
        EXPECT_EQ(a.estimate[i].theta, b.estimate[i].theta);
        differs = differs || a.estimate[i].x != c.estimate[i].x;
    }
    EXPECT_TRUE(differs);
}

TEST(GridSlam, ParticlesShareMapBlocks) {
    RbpfConfig config;
    config.particles = 20;
    // Resampling at every scan: copies of one parent share its blocks, so the lineages that
    // survive share the map behind the robot (with no resampling at all the maps of the
    // particles are all different, and nothing can be shared).
    config.resample_neff_fraction = 1.0;
    GridSlam slam(config);
    const auto world = testing::make_corridor();
    // Along the corridor with a 4 m sensor: the map behind the robot is no longer written, so
    // the particles' maps share it (copy-on-write) instead of holding 20 copies.
    for (int i = 0; i < 100; ++i) {
        const Pose2 p(1.0 + 0.3 * i, 1.0, 0.0);
        slam.update(p, testing::cast(world, p, 181, 4.0));
    }
    std::vector<const DistanceMap*> maps;
    std::size_t total = 0;
    for (std::size_t i = 0; i < slam.particle_count(); ++i) {
        maps.push_back(&slam.map(i));
        total += slam.map(i).block_count();
    }
    EXPECT_LT(DistanceMap::distinct_blocks(maps), total / 2);
    EXPECT_LT(slam.memory_bytes(), total * DistanceMap::block_bytes() / 2);
    EXPECT_NEAR(slam.pose(slam.best_particle()).x, 1.0 + 0.3 * 99, 0.2);
}

TEST(GridSlam, BadInputIsReportedOrSkipped) {
    RbpfConfig config;
    config.particles = 4;
    GridSlam slam(config);
    const auto world = testing::make_world();
    const Pose2 p(3, 1, 0);
    EXPECT_EQ(slam.update(p, testing::cast(world, p)).status, SlamStatus::kFirstScan);
    // A jump of 1000 m: the motion is skipped, the scan still matches where the robot is.
    const SlamUpdate jump = slam.update(Pose2(1003, 1, 0), testing::cast(world, p));
    EXPECT_EQ(jump.status, SlamStatus::kOdometryJump);
    EXPECT_NEAR(jump.best_pose.x, 3.0, 0.05);
    // Zero beams: moved by odometry only.
    RangeScan empty = testing::cast(world, p);
    empty.ranges.clear();
    EXPECT_EQ(slam.update(Pose2(1003.1, 1, 0), empty).status, SlamStatus::kFewBeams);
    // NaN ranges are not returns.
    RangeScan nan = testing::cast(world, p);
    nan.ranges.assign(nan.size(), std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(slam.update(Pose2(1003.1, 1, 0), nan).status, SlamStatus::kFewBeams);
    // Poses of 1e300 or NaN: rejected before anything changes.
    EXPECT_THROW(slam.update(Pose2(1e300, 0, 0), testing::cast(world, p)), std::invalid_argument);
    EXPECT_THROW(slam.update(Pose2(std::nan(""), 0, 0), testing::cast(world, p)),
                 std::invalid_argument);
    EXPECT_EQ(slam.trajectory(0).size(), 4u);
    RbpfConfig bad;
    bad.particles = 0;
    EXPECT_THROW(GridSlam{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::slam
