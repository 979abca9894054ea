#include "localization/odometry_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace monoscan::localization {
namespace {

std::vector<Pose2> straight_line(int n, double step) {
    std::vector<Pose2> poses;
    for (int i = 0; i < n; ++i) poses.emplace_back(i * step, 0.0, 0.0);
    return poses;
}

TEST(OdometryNoise, ZeroNoiseReproducesAndSeedIsDeterministic) {
    const auto ref = straight_line(10, 0.3);
    const auto same = noisy_odometry(ref, {0.0, 0.0}, 1);
    for (std::size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(same[i].x, ref[i].x, 1e-12);
    const auto a = noisy_odometry(ref, {}, 42), b = noisy_odometry(ref, {}, 42);
    const auto c = noisy_odometry(ref, {}, 43);
    EXPECT_EQ(a.back().x, b.back().x);
    EXPECT_NE(a.back().x, c.back().x);
    EXPECT_TRUE(noisy_odometry({}, {}, 1).empty());
    EXPECT_THROW(noisy_odometry(ref, {-1.0, 0.0}, 1), std::invalid_argument);
}

// Per metre driven, the heading error has a standard deviation of 2 degrees and the distance
// error of 5%.
TEST(OdometryNoise, StatisticsMatchTheDocumentedModel) {
    const auto ref = straight_line(2, 1.0);  // one 1 m step
    double h2 = 0.0, x2 = 0.0;
    const int n = 4000;
    for (int s = 0; s < n; ++s) {
        const auto odom = noisy_odometry(ref, {}, static_cast<std::uint64_t>(s));
        h2 += odom[1].theta * odom[1].theta;
        x2 += (odom[1].x - 1.0) * (odom[1].x - 1.0);
    }
    EXPECT_NEAR(std::sqrt(h2 / n), 2.0 * std::numbers::pi / 180.0, 0.002);
    EXPECT_NEAR(std::sqrt(x2 / n), 0.05, 0.003);
}

}  // namespace
}  // namespace monoscan::localization
