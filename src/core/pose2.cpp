#include "core/pose2.hpp"

#include <cmath>
#include <numbers>

namespace monoscan {

double normalize_angle(double a) {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    a = std::fmod(a, two_pi);
    if (a <= -std::numbers::pi) a += two_pi;
    if (a > std::numbers::pi) a -= two_pi;
    return a;
}

Pose2::Pose2(double x_m, double y_m, double theta_rad)
    : x(x_m), y(y_m), theta(normalize_angle(theta_rad)) {}

Pose2 Pose2::operator*(const Pose2& o) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * o.x - s * o.y, y + s * o.x + c * o.y, theta + o.theta};
}

Pose2 Pose2::inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-(c * x + s * y), s * x - c * y, -theta};
}

Pose2 Pose2::between(const Pose2& other) const { return inverse() * other; }

Eigen::Vector2d Pose2::operator*(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
}

Eigen::Matrix3d Pose2::matrix() const {
    const double c = std::cos(theta), s = std::sin(theta);
    Eigen::Matrix3d m;
    m << c, -s, x, s, c, y, 0, 0, 1;
    return m;
}

}  // namespace monoscan
