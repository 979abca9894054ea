#include "localization/motion_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace monoscan::localization {
namespace {

void expect_pose_near(const Pose2& a, const Pose2& b, double tol) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(normalize_angle(a.theta - b.theta), 0.0, tol);
}

TEST(MotionModel, DeltaRoundTripsForwardBackwardAndTurnInPlace) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int i = 0; i < 200; ++i) {
        const Pose2 a(u(rng), u(rng), 1.5 * u(rng)), b(u(rng), u(rng), 1.5 * u(rng));
        expect_pose_near(apply_delta(a, odometry_delta(a, b)), b, 1e-9);
    }
    const OdometryDelta back = odometry_delta(Pose2(0, 0, 0), Pose2(-1, 0, 0));
    EXPECT_NEAR(back.trans, -1.0, 1e-12);
    EXPECT_NEAR(back.rot1, 0.0, 1e-12);
    const OdometryDelta spin = odometry_delta(Pose2(1, 1, 0), Pose2(1, 1, 1.0));
    EXPECT_EQ(spin.trans, 0.0);
    EXPECT_NEAR(spin.rot2, 1.0, 1e-12);
}

TEST(MotionModel, NoiseFreeIsExactAndNoiseScalesWithMotion) {
    LocalizationConfig c;
    c.alpha1 = c.alpha2 = c.alpha3 = c.alpha4 = 0.0;
    std::mt19937_64 rng(1);
    const Pose2 start(1, 2, 0.3), end(2, 2.5, -0.2);
    expect_pose_near(sample_motion_model_odometry(start, odometry_delta(start, end), c, rng), end,
                     1e-12);
    // Translation noise only: the standard deviation of the distance is sqrt(alpha3) * d.
    c.alpha3 = 0.01;
    const OdometryDelta d = odometry_delta(Pose2(), Pose2(2.0, 0.0, 0.0));
    double sum = 0.0, sum_sq = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const double x = sample_motion_model_odometry(Pose2(), d, c, rng).x;
        sum += x;
        sum_sq += x * x;
    }
    const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
    EXPECT_NEAR(mean, 2.0, 0.01);
    EXPECT_NEAR(sd, 0.1 * 2.0, 0.01);
}

}  // namespace
}  // namespace monoscan::localization
