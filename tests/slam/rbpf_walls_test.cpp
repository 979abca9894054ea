// Taylor et al.'s wall constraints fused into the grid SLAM particle filter (`slam --walls`):
// the per-particle correction is bounded, and in a corridor seen through a camera-like scan
// (60 degrees, 5 m, sigmas growing with range) with drifting odometry it lowers the heading
// error of the filter.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "localization/odometry_noise.hpp"
#include "slam/rbpf.hpp"
#include "slam/wall_run_metrics.hpp"
#include "slam_world.hpp"

namespace monoscan::slam {
namespace {

constexpr double kWallTestDeg = std::numbers::pi / 180.0;

// Down 24 m of the 40 m corridor and back, 0.25 m per step, turning on the spot at the far end.
std::vector<Pose2> walls_corridor_drive() {
    std::vector<Pose2> poses;
    for (double x = 1.0; x <= 25.0; x += 0.25) poses.emplace_back(x, 1.0, 0.0);
    for (int k = 1; k <= 12; ++k) poses.emplace_back(25.0, 1.0, k * std::numbers::pi / 12);
    for (double x = 25.0; x >= 1.0; x -= 0.25) poses.emplace_back(x, 1.0, std::numbers::pi);
    return poses;
}

RangeScan walls_camera_scan(const std::vector<testing::Segment>& world, const Pose2& pose) {
    RangeScan s = testing::cast_fov(world, pose, 61, 60.0 * kWallTestDeg, 5.0);
    for (const float r : s.ranges)  // a camera's range sigma grows with the square of the range
        s.sigmas.push_back(std::isfinite(r) ? 0.01f + 0.02f * r * r : 0.5f);
    return s;
}

struct WallRun {
    std::vector<Pose2> estimate;
    std::vector<SlamUpdate> updates;
};

WallRun run_walls(const std::vector<Pose2>& truth, const std::vector<Pose2>& odometry, bool walls,
                  double max_step_deg, std::uint64_t seed) {
    RbpfConfig config;
    config.particles = 6;
    config.seed = seed;
    config.walls.enabled = walls;
    config.walls.max_correction_deg = max_step_deg;
    GridSlam slam(config);
    const auto world = testing::make_corridor();
    WallRun r;
    for (std::size_t i = 0; i < truth.size(); ++i)
        r.updates.push_back(slam.update(odometry[i], walls_camera_scan(world, truth[i])));
    r.estimate = slam.trajectory(slam.best_particle());
    return r;
}

double heading_error_deg(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth) {
    return trajectory_error(anchor_trajectory(estimate, truth.front()), truth).heading_mean_deg;
}

// Heading drift: 2 degrees of heading noise per metre driven (4x the benchmark's).
std::vector<Pose2> walls_drifting_odometry(const std::vector<Pose2>& truth, std::uint64_t seed) {
    return localization::noisy_odometry_rtr(
        truth, localization::RtrOdometryNoise{0.02, 2.0 * kWallTestDeg, 0.02, 0.005}, seed);
}

TEST(ClampCorrection, NeverExceedsItsLimit) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> value(-1.0, 1.0), limit(0.0, 0.1);
    for (int k = 0; k < 1000; ++k) {
        const double v = value(rng), l = limit(rng), c = clamp_correction(v, l);
        EXPECT_LE(std::abs(c), l);
        EXPECT_EQ(c, std::abs(v) <= l ? v : std::copysign(l, v));
    }
}

TEST(GridSlamWalls, NoParticleHeadingMovesByMoreThanTheLimit) {
    const auto truth = walls_corridor_drive();
    // Strong drift, so that the walls ask for more than the limit.
    const auto odometry = localization::noisy_odometry_rtr(
        truth, localization::RtrOdometryNoise{0.05, 6.0 * kWallTestDeg, 0.02, 0.005}, 3);
    const double limit_deg = 0.2;
    const WallRun r = run_walls(truth, odometry, true, limit_deg, 1);
    int at_limit = 0, applied = 0;
    for (const SlamUpdate& u : r.updates) {
        EXPECT_LE(u.wall_correction_max_rad, limit_deg * kWallTestDeg + 1e-12);
        EXPECT_GE(u.wall_correction_max_rad, 0.0);
        applied += u.walls_applied;
        at_limit += u.wall_correction_max_rad > 0.99 * limit_deg * kWallTestDeg;
    }
    EXPECT_GT(applied, static_cast<int>(r.updates.size()) / 2);  // the walls were seen
    EXPECT_GT(at_limit, 0);  // and the limit was what held some corrections back
}

TEST(GridSlamWalls, LowerTheHeadingErrorInACorridor) {
    const auto truth = walls_corridor_drive();
    double plain_sum = 0.0, walls_sum = 0.0;
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        const auto odometry = walls_drifting_odometry(truth, 10 + seed);
        const double plain =
            heading_error_deg(run_walls(truth, odometry, false, 1.0, seed).estimate, truth);
        const double walls =
            heading_error_deg(run_walls(truth, odometry, true, 1.0, seed).estimate, truth);
        std::cout << "seed " << seed << ": heading error plain " << plain << " deg, walls " << walls
                  << " deg, odometry " << heading_error_deg(odometry, truth) << " deg\n";
        plain_sum += plain;
        walls_sum += walls;
    }
    EXPECT_LT(walls_sum, 0.7 * plain_sum);
    EXPECT_LT(walls_sum / 2, 1.0);  // the bound: <= 1 degree mean
}

TEST(RbpfWallConfig, ValidateNamesTheField) {
    RbpfConfig c;
    c.walls.max_correction_deg = 0.0;
    try {
        c.validate();
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("max_correction_deg"), std::string::npos);
    }
}

}  // namespace
}  // namespace monoscan::slam
