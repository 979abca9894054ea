#include "localization/odometry_noise.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace monoscan::localization {

std::vector<Pose2> noisy_odometry(const std::vector<Pose2>& reference, const OdometryNoise& noise,
                                  std::uint64_t seed) {
    if (!(noise.translation_fraction >= 0.0) || !(noise.heading_rad_per_m >= 0.0))
        throw std::invalid_argument("OdometryNoise: noise must be >= 0");
    std::vector<Pose2> odom;
    odom.reserve(reference.size());
    if (reference.empty()) return odom;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    odom.push_back(reference.front());
    for (std::size_t k = 1; k < reference.size(); ++k) {
        const Pose2 step = reference[k - 1].between(reference[k]);
        const double d = std::hypot(step.x, step.y);
        const double st = noise.translation_fraction * d, sh = noise.heading_rad_per_m * d;
        const Pose2 noisy(step.x + st * normal(rng), step.y + st * normal(rng),
                          step.theta + sh * normal(rng));
        odom.push_back(odom.back() * noisy);
    }
    return odom;
}

}  // namespace monoscan::localization

#include "localization/motion_model.hpp"

namespace monoscan::localization {

std::vector<Pose2> noisy_odometry_rtr(const std::vector<Pose2>& reference,
                                      const RtrOdometryNoise& noise, std::uint64_t seed) {
    for (double v :
         {noise.rot_from_rot, noise.rot_from_trans, noise.trans_from_trans, noise.trans_from_rot})
        if (!(std::isfinite(v) && v >= 0.0))
            throw std::invalid_argument("RtrOdometryNoise: noise must be finite and >= 0");
    std::vector<Pose2> odom;
    odom.reserve(reference.size());
    if (reference.empty()) return odom;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    odom.push_back(reference.front());
    for (std::size_t k = 1; k < reference.size(); ++k) {
        const OdometryDelta d = odometry_delta(reference[k - 1], reference[k]);
        const double t = std::abs(d.trans), r1 = std::abs(d.rot1), r2 = std::abs(d.rot2);
        OdometryDelta noisy = d;
        noisy.rot1 += (noise.rot_from_rot * r1 + noise.rot_from_trans * t) * normal(rng);
        noisy.trans +=
            (noise.trans_from_trans * t + noise.trans_from_rot * (r1 + r2)) * normal(rng);
        noisy.rot2 += (noise.rot_from_rot * r2 + noise.rot_from_trans * t) * normal(rng);
        odom.push_back(apply_delta(odom.back(), noisy));
    }
    return odom;
}

}  // namespace monoscan::localization
