#include "localization/trajectory_error.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "localization/odometry_noise.hpp"

namespace monoscan::localization {
namespace {

TEST(AbsoluteTrajectoryError, ARigidlyMovedCopyHasNoError) {
    std::vector<Pose2> ref, est;
    const Pose2 T(5.0, -2.0, 1.1);
    for (int i = 0; i < 30; ++i) {
        ref.emplace_back(0.3 * i, std::sin(0.2 * i), 0.1 * i);
        est.push_back(T * ref.back());
    }
    const TrajectoryError e = absolute_trajectory_error(est, ref);
    EXPECT_NEAR(e.rmse_m, 0.0, 1e-9);
    EXPECT_NEAR(e.T_reference_estimate.theta, -1.1, 1e-9);
}

TEST(AbsoluteTrajectoryError, MatchesABruteForceSearchOverAlignments) {
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0.0, 0.2);
    std::vector<Pose2> ref, est;
    for (int i = 0; i < 25; ++i) {
        ref.emplace_back(0.5 * i, 0.1 * i * i, 0.0);
        est.emplace_back(ref.back().x + n(rng) + 1.0, ref.back().y + n(rng), 0.0);
    }
    const double rmse = absolute_trajectory_error(est, ref).rmse_m;
    // Slow reference: no rigid transform on a grid around the optimum does better.
    double best = 1e9;
    for (double th = -0.1; th <= 0.1; th += 0.002)
        for (double tx = -1.5; tx <= -0.5; tx += 0.01)
            for (double ty = -0.5; ty <= 0.5; ty += 0.01) {
                const Pose2 T(tx, ty, th);
                double s = 0;
                for (std::size_t i = 0; i < est.size(); ++i) {
                    const Eigen::Vector2d p = T * Eigen::Vector2d(est[i].x, est[i].y);
                    s += (p - Eigen::Vector2d(ref[i].x, ref[i].y)).squaredNorm();
                }
                best = std::min(best, std::sqrt(s / static_cast<double>(est.size())));
            }
    EXPECT_LE(rmse, best + 1e-9);
    EXPECT_GT(rmse, best - 0.01);
    EXPECT_THROW(absolute_trajectory_error({}, {}), std::invalid_argument);
    EXPECT_THROW(absolute_trajectory_error({Pose2()}, {}), std::invalid_argument);
}

TEST(RtrOdometryNoise, ZeroNoiseIsTheReferenceAndNoiseGrowsWithDistance) {
    std::vector<Pose2> ref;
    for (int i = 0; i < 200; ++i) ref.emplace_back(0.5 * i, 0.0, 0.0);
    const auto same = noisy_odometry_rtr(ref, RtrOdometryNoise{0, 0, 0, 0}, 1);
    EXPECT_NEAR(same.back().x, ref.back().x, 1e-9);
    // 200 steps of 0.5 m: the along-track sd is 0.02 * 0.5 * sqrt(199) = 0.14 m; heading noise
    // makes the cross-track error grow faster. Averaged over seeds, the end is metres off.
    double err = 0;
    for (std::uint64_t s = 1; s <= 20; ++s) {
        const auto o = noisy_odometry_rtr(ref, RtrOdometryNoise{}, s);
        err += std::hypot(o.back().x - ref.back().x, o.back().y - ref.back().y) / 20;
    }
    EXPECT_GT(err, 1.0);
    EXPECT_LT(err, 30.0);
    EXPECT_THROW(noisy_odometry_rtr(ref, RtrOdometryNoise{-1, 0, 0, 0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::localization
