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
