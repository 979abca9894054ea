#pragma once
// The odometry motion model (Thrun, Burgard, Fox, Probabilistic Robotics, table 5.6): the
// relative motion between two odometry poses is split into rotate-translate-rotate, and each
// part is perturbed with noise whose variance grows with the motion (alpha1..alpha4).

#include <random>

#include "core/pose2.hpp"
#include "localization/config.hpp"

namespace monoscan::localization {

struct OdometryDelta {
    double rot1 = 0.0;   ///< radians, turn towards the direction of travel
    double trans = 0.0;  ///< metres (negative when driving backwards)
    double rot2 = 0.0;   ///< radians, final turn
};

/// The rotate-translate-rotate decomposition of odom_prev -> odom_now. Backward motion is a
/// negative translation (so rot1 stays small), and a tiny translation has rot1 = 0.
OdometryDelta odometry_delta(const Pose2& odom_prev, const Pose2& odom_now);

/// Applies `delta` to `pose`, exactly.
Pose2 apply_delta(const Pose2& pose, const OdometryDelta& delta);

/// sample_motion_model_odometry: `pose` moved by `delta` with noise drawn from `rng`.
Pose2 sample_motion_model_odometry(const Pose2& pose, const OdometryDelta& delta,
                                   const LocalizationConfig& config, std::mt19937_64& rng);

}  // namespace monoscan::localization
