#include "localization/motion_model.hpp"

#include <cmath>
#include <numbers>

namespace monoscan::localization {

OdometryDelta odometry_delta(const Pose2& a, const Pose2& b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    OdometryDelta d;
    d.trans = std::hypot(dx, dy);
    // Below 1 cm the direction of travel is noise; amcl does the same.
    d.rot1 = d.trans < 0.01 ? 0.0 : normalize_angle(std::atan2(dy, dx) - a.theta);
    if (std::abs(d.rot1) > std::numbers::pi / 2) {  // driving backwards
        d.rot1 = normalize_angle(d.rot1 + std::numbers::pi);
        d.trans = -d.trans;
    }
    d.rot2 = normalize_angle(b.theta - a.theta - d.rot1);
    return d;
}

Pose2 apply_delta(const Pose2& p, const OdometryDelta& d) {
    const double heading = p.theta + d.rot1;
    return {p.x + d.trans * std::cos(heading), p.y + d.trans * std::sin(heading), heading + d.rot2};
}

Pose2 sample_motion_model_odometry(const Pose2& pose, const OdometryDelta& d,
                                   const LocalizationConfig& c, std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    const double r1 = d.rot1 * d.rot1, t = d.trans * d.trans, r2 = d.rot2 * d.rot2;
    // Probabilistic Robotics table 5.6, lines 5-7 (variances, hence the square roots).
    OdometryDelta noisy;
    noisy.rot1 = d.rot1 - std::sqrt(c.alpha1 * r1 + c.alpha2 * t) * normal(rng);
    noisy.trans = d.trans - std::sqrt(c.alpha3 * t + c.alpha4 * (r1 + r2)) * normal(rng);
    noisy.rot2 = d.rot2 - std::sqrt(c.alpha1 * r2 + c.alpha2 * t) * normal(rng);
    return apply_delta(pose, noisy);
}

}  // namespace monoscan::localization
