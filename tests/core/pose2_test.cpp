#include "core/pose2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace monoscan {
namespace {

void expect_near(const Pose2& a, const Pose2& b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(normalize_angle(a.theta - b.theta), 0.0, tol);
}

TEST(Pose2, ComposeMatchesMatrices) {
    const Pose2 a(1.0, 2.0, 0.5), b(-0.3, 0.7, -1.2);
    const Eigen::Matrix3d m = a.matrix() * b.matrix();
    const Pose2 c = a * b;
    EXPECT_NEAR(c.x, m(0, 2), 1e-12);
    EXPECT_NEAR(c.y, m(1, 2), 1e-12);
    EXPECT_NEAR(c.theta, std::atan2(m(1, 0), m(0, 0)), 1e-12);
}

TEST(Pose2, InverseAndBetweenProperties) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-5, 5);
    for (int i = 0; i < 100; ++i) {
        const Pose2 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
        expect_near(a * a.inverse(), Pose2(), 1e-9);
        expect_near(a * a.between(b), b, 1e-9);
        const Eigen::Vector2d p(u(rng), u(rng));
        EXPECT_LT(((a * b) * p - a * (b * p)).norm(), 1e-9);
    }
}

TEST(Pose2, PointTransformRotatesCounterClockwise) {
    const Pose2 T_world_robot(1.0, 0.0, std::numbers::pi / 2);
    const Eigen::Vector2d p = T_world_robot * Eigen::Vector2d(1.0, 0.0);
    EXPECT_NEAR(p.x(), 1.0, 1e-12);
    EXPECT_NEAR(p.y(), 1.0, 1e-12);
}

TEST(Pose2, NormalizeAngleRange) {
    EXPECT_NEAR(normalize_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
    EXPECT_NEAR(normalize_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
    EXPECT_NEAR(normalize_angle(0.25 - 4 * std::numbers::pi), 0.25, 1e-12);
}

}  // namespace
}  // namespace monoscan
