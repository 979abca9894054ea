#include "localization/mcl.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "localization/odometry_noise.hpp"
#include "synthetic_world.hpp"

namespace monoscan::localization {
namespace {

// A drive around the room's free middle: along the bottom, then up the right side, then left.
std::vector<Pose2> drive_path() {
    std::vector<Pose2> poses;
    for (int i = 0; i <= 25; ++i) poses.emplace_back(0.7 + 0.1 * i, 0.5, 0.0);
    for (int i = 1; i <= 4; ++i) poses.emplace_back(3.2, 0.5 + 0.05 * i, std::numbers::pi / 8 * i);
    for (int i = 1; i <= 11; ++i) poses.emplace_back(3.2, 0.7 + 0.2 * i, std::numbers::pi / 2);
    for (int i = 1; i <= 8; ++i) poses.emplace_back(3.2 - 0.1 * i, 2.9 + 0.1 * i, 2.3);
    return poses;
}

double position_error(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(MonteCarloLocalizer, TracksWithNoisyOdometry) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 2.0);
    LocalizationConfig c;
    c.particles = 200;
    MonteCarloLocalizer mcl(c, field);
    const auto truth = drive_path();
    const auto odom = noisy_odometry(truth, {}, 7);
    mcl.initialize_pose(Pose2(truth[0].x + 0.1, truth[0].y - 0.1, truth[0].theta + 0.05));
    double error_sum = 0.0, heading_sum = 0.0;
    int counted = 0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
        const RangeScan scan = testing::cast_scan(room, truth[k], 91, std::numbers::pi, 6.0);
        const UpdateResult r = mcl.update(odom[k], scan);
        EXPECT_EQ(r.status, UpdateStatus::kOk);
        EXPECT_EQ(r.beams_used, 60) << k;
        if (k >= 5) {
            error_sum += position_error(r.estimate, truth[k]);
            heading_sum += std::abs(normalize_angle(r.estimate.theta - truth[k].theta));
            ++counted;
        }
    }
    EXPECT_LT(error_sum / counted, 0.05);
    EXPECT_LT(heading_sum / counted, 2.0 * std::numbers::pi / 180.0);
}

TEST(MonteCarloLocalizer, GlobalLocalizationConverges) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 2.0);
    LocalizationConfig c;
    c.particles = 2000;
    c.beams = 40;
    c.global_oversampling = 10;  // 20000 draws cover this small room; keeps the test fast
    MonteCarloLocalizer mcl(c, field);
    mcl.initialize_global();
    const auto truth = drive_path();
    const auto odom = noisy_odometry(truth, {}, 3);
    int converged_at = -1;
    for (std::size_t k = 0; k < truth.size(); ++k) {
        const RangeScan scan =
            testing::cast_scan(room, truth[k], 72, 2.0 * std::numbers::pi * 71 / 72, 6.0);
        const UpdateResult r = mcl.update(odom[k], scan);
        if (converged_at < 0 && position_error(r.estimate, truth[k]) < 0.2 && r.converged)
            converged_at = static_cast<int>(k);
    }
    EXPECT_GE(converged_at, 0);
    EXPECT_LE(converged_at, 30);
    EXPECT_LT(position_error(mcl.estimate(), truth.back()), 0.1);
}

TEST(MonteCarloLocalizer, CameraLikeScansWithSigmasTrack) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 2.0);
    LocalizationConfig c;
    c.particles = 200;
    MonteCarloLocalizer mcl(c, field);
    const auto truth = drive_path();
    const auto odom = noisy_odometry(truth, {}, 11);
    mcl.initialize_pose(truth[0]);
    std::mt19937_64 rng(2);
    double error_sum = 0.0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
        RangeScan scan = testing::cast_scan(room, truth[k], 64, std::numbers::pi / 3, 4.0);
        for (float& r : scan.ranges) {  // camera-like: sigma grows with range squared
            const float sigma = 0.02f + 0.02f * (std::isfinite(r) ? r * r : 0.0f);
            scan.sigmas.push_back(sigma);
            if (std::isfinite(r)) r += sigma * std::normal_distribution<float>(0.0f, 1.0f)(rng);
        }
        error_sum += position_error(mcl.update(odom[k], scan).estimate, truth[k]);
    }
    EXPECT_LT(error_sum / double(truth.size()), 0.1);
}

TEST(MonteCarloLocalizer, ReportsNoBeamsJumpsAndMisuse) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 2.0);
    LocalizationConfig c;
    c.particles = 50;
    MonteCarloLocalizer mcl(c, field);
    RangeScan empty = testing::cast_scan(room, Pose2(1, 1, 0), 10, 1.0, 4.0);
    EXPECT_THROW(mcl.update(Pose2(), empty), std::logic_error);
    mcl.initialize_pose(Pose2(1, 1, 0));
    for (float& r : empty.ranges) r = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(mcl.update(Pose2(), empty).status, UpdateStatus::kNoBeams);
    const RangeScan scan = testing::cast_scan(room, Pose2(1, 1, 0), 10, 1.0, 4.0);
    EXPECT_EQ(mcl.update(Pose2(50.0, 0.0, 0.0), scan).status, UpdateStatus::kOdometryJump);
    EXPECT_EQ(mcl.update(Pose2(50.1, 0.0, 0.0), scan).status, UpdateStatus::kOk);
    RangeScan bad = scan;
    bad.sigmas = {1.0f};
    EXPECT_THROW(mcl.update(Pose2(), bad), std::invalid_argument);
}

// Adaptive tempering: a likelihood far narrower than the particle spacing (global start) would
// leave a handful of particles; tempered, the update keeps min_neff_ratio of the sample size.
TEST(MonteCarloLocalizer, TemperingKeepsTheEffectiveSampleSize) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 2.0);
    const RangeScan scan =
        testing::cast_scan(room, Pose2(2.0, 1.5, 0.3), 91, std::numbers::pi, 6.0);
    for (const double ratio : {0.0, 0.1, 0.3}) {
        LocalizationConfig c;
        c.particles = 1000;
        c.min_neff_ratio = ratio;
        c.resample_neff_fraction = 0.0;  // look at the weights, not a resampled set
        c.global_oversampling = 1;
        MonteCarloLocalizer mcl(c, field);
        mcl.initialize_global();
        const UpdateResult r = mcl.update(Pose2(), scan);
        if (ratio == 0.0) {
            EXPECT_DOUBLE_EQ(r.likelihood_exponent, c.log_likelihood_scale);
            EXPECT_LT(r.neff, 0.1 * c.particles);  // untempered, the set collapses
        } else {
            EXPECT_LT(r.likelihood_exponent, c.log_likelihood_scale);
            EXPECT_GT(r.likelihood_exponent, 0.0);
            EXPECT_GE(r.neff, ratio * c.particles * (1.0 - 1e-9));
            EXPECT_LT(r.neff, 1.2 * ratio * c.particles);  // the largest exponent that keeps it
        }
        double total = 0.0;
        for (const Particle& p : mcl.particles()) total += p.weight;
        EXPECT_NEAR(total, 1.0, 1e-9);
    }
}

// The oversampled global start: 4 N uniform poses until the first scan picks N of them.
TEST(MonteCarloLocalizer, OversampledGlobalStartResamplesToTheParticleCount) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 2.0);
    LocalizationConfig c;
    c.particles = 300;
    c.global_oversampling = 4;
    MonteCarloLocalizer mcl(c, field);
    mcl.initialize_global();
    EXPECT_EQ(mcl.particles().size(), 1200u);
    RangeScan nothing = testing::cast_scan(room, Pose2(2.0, 1.5, 0.3), 31, 1.0, 6.0);
    nothing.ranges.assign(nothing.ranges.size(), std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(mcl.update(Pose2(), nothing).status, UpdateStatus::kNoBeams);
    EXPECT_EQ(mcl.particles().size(), 1200u);  // no evidence yet: keep them all
    const UpdateResult r = mcl.update(
        Pose2(), testing::cast_scan(room, Pose2(2.0, 1.5, 0.3), 91, std::numbers::pi, 6.0));
    EXPECT_TRUE(r.resampled);
    ASSERT_EQ(mcl.particles().size(), 300u);
    for (const Particle& p : mcl.particles()) EXPECT_DOUBLE_EQ(p.weight, 1.0 / 300);
}

// The free-space prior: two poses the scan cannot tell apart, one in free space and one in
// unknown space, and the one outside weighs non_free_pose_weight
// times the one inside; tempering does not soften it; 1 turns it off.
TEST(MonteCarloLocalizer, PosesOutsideFreeSpaceWeighLess) {
    // 2 m x 1 m, no surface at all: free on the left half, unknown on the right.
    mapping::OccupancyGrid grid(mapping::GridGeometry(0.05, Eigen::Vector2d(0, 0), 40, 20), 0.0f);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) grid.at({x, y}) = -3.0f;
    const LikelihoodField field(grid, mapping::MappingConfig{}, 2.0);
    const Pose2 inside(0.5, 0.5, 0.0), outside(1.5, 0.5, 0.0);
    ASSERT_TRUE(field.is_free(inside.x, inside.y));
    ASSERT_FALSE(field.is_free(outside.x, outside.y));
    RangeScan scan;  // one free ray too short to reach anything from either pose
    scan.angle_min = 0.0;
    scan.angle_increment = 0.0;
    scan.range_min = 0.05;
    scan.range_max = 0.3;
    scan.ranges = {std::numeric_limits<float>::infinity()};
    for (const double weight : {0.05, 0.2, 1.0}) {
        LocalizationConfig c;
        c.non_free_pose_weight = weight;
        c.resample_neff_fraction = 0.0;
        c.min_neff_ratio = 0.9;  // tempering flattens the scan's evidence, not the prior
        MonteCarloLocalizer mcl(c, field);
        mcl.initialize_particles({{inside, 1.0}, {outside, 1.0}});
        EXPECT_EQ(mcl.update(Pose2(), scan).status, UpdateStatus::kOk);
        const auto& p = mcl.particles();
        EXPECT_NEAR(p[1].weight / p[0].weight, weight, 1e-6 * weight) << weight;
    }
    LocalizationConfig bad;
    bad.non_free_pose_weight = 0.0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
}

// Beams with no return: a pose whose free rays run through a wall is less likely than one whose
// rays are free, and with free_ray_max_m = 0 such a scan carries no information.
TEST(MonteCarloLocalizer, FreeRaysPenalisePosesWhoseRaysCrossWalls) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 2.0);
    RangeScan scan;
    scan.angle_min = -0.5;
    scan.angle_increment = 0.05;
    scan.range_min = 0.05;
    scan.range_max = 2.0;
    scan.ranges.assign(21, std::numeric_limits<float>::infinity());
    const Pose2 clear(2.0, 1.5, 0.0), through_wall(5.0, 2.0, 0.0);  // the wall at x = 6
    for (const double free_ray_max : {8.0, 0.0}) {
        LocalizationConfig c;
        c.free_ray_max_m = free_ray_max;
        c.resample_neff_fraction = 0.0;
        MonteCarloLocalizer mcl(c, field);
        mcl.initialize_particles({{clear, 1.0}, {through_wall, 1.0}});
        const UpdateResult r = mcl.update(Pose2(), scan);
        const auto& p = mcl.particles();
        if (free_ray_max > 0.0) {
            EXPECT_EQ(r.status, UpdateStatus::kOk);
            EXPECT_EQ(r.beams_used, 21);
            EXPECT_GT(p[0].weight, 100.0 * p[1].weight);
            // Capped at 5 free rays (the 0th, 4th, 8th, 12th and 16th): fewer, still decisive.
            c.max_free_rays = 5;
            MonteCarloLocalizer capped(c, field);
            capped.initialize_particles({{clear, 1.0}, {through_wall, 1.0}});
            EXPECT_EQ(capped.update(Pose2(), scan).beams_used, 5);
            EXPECT_GT(capped.particles()[0].weight, 10.0 * capped.particles()[1].weight);
            EXPECT_LT(capped.particles()[0].weight / capped.particles()[1].weight,
                      p[0].weight / p[1].weight);
        } else {
            EXPECT_EQ(r.status, UpdateStatus::kNoBeams);
            EXPECT_DOUBLE_EQ(p[0].weight, p[1].weight);
        }
    }
    LocalizationConfig c;
    MonteCarloLocalizer mcl(c, field);
    EXPECT_THROW(mcl.initialize_particles({}), std::invalid_argument);
    EXPECT_THROW(mcl.initialize_particles({{clear, -1.0}}), std::invalid_argument);
}

// Low-variance resampling: particle i is copied floor(N w_i) or ceil(N w_i) times.
TEST(MonteCarloLocalizer, LowVarianceResamplingProperties) {
    std::mt19937_64 rng(9);
    for (int trial = 0; trial < 50; ++trial) {
        const int n = 10 + trial;
        std::vector<Particle> particles(n);
        double total = 0.0;
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int i = 0; i < n; ++i) {
            particles[i].pose = Pose2(i, 0, 0);
            particles[i].weight = trial % 3 == 0 && i % 4 ? 0.0 : u(rng);
            total += particles[i].weight;
        }
        for (auto& p : particles) p.weight /= total;
        std::vector<Particle> out;
        MonteCarloLocalizer::low_variance_resample(particles, out, rng);
        ASSERT_EQ(out.size(), particles.size());
        std::vector<int> count(n, 0);
        for (const auto& p : out) {
            ++count[static_cast<int>(p.pose.x)];
            EXPECT_DOUBLE_EQ(p.weight, 1.0 / n);
        }
        for (int i = 0; i < n; ++i) {
            const double expected = n * particles[i].weight;
            EXPECT_GE(count[i], std::floor(expected - 1e-9));
            EXPECT_LE(count[i], std::ceil(expected + 1e-9));
        }
    }
}

}  // namespace
}  // namespace monoscan::localization
