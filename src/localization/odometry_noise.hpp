#pragma once
// Synthetic wheel odometry from a reference trajectory, for localization experiments on logs
// whose poses are already corrected (the CARMEN logs in ../shared/data/carmen). Each step
// between consecutive reference poses, of length d metres, is perturbed in the robot frame:
//   forward and sideways:  N(0, (translation_fraction * d)^2) each,
//   heading:               N(0, (heading_rad_per_m * d)^2),
// and the noisy steps are chained from the first reference pose, so the error accumulates
// like real odometry drift. The default is 5% of distance and 2 degrees per metre.

#include <cstdint>
#include <numbers>
#include <vector>

#include "core/pose2.hpp"

namespace monoscan::localization {

struct OdometryNoise {
    double translation_fraction = 0.05;  ///< standard deviation per metre driven
    double heading_rad_per_m = 2.0 * std::numbers::pi / 180.0;  ///< radians per metre driven
};

/// Throws std::invalid_argument for negative noise.
std::vector<Pose2> noisy_odometry(const std::vector<Pose2>& reference, const OdometryNoise& noise,
                                  std::uint64_t seed);

}  // namespace monoscan::localization

namespace monoscan::localization {

/// The rotate-translate-rotate noise model of the SLAM benchmarks (standard deviations, as in
/// the SLAM issue): each step between consecutive reference poses is split into rot1, trans,
/// rot2 (odometry_delta) and perturbed with
///   sd_rot_k = rot_from_rot |rot_k| + rot_from_trans |trans|,
///   sd_trans = trans_from_trans |trans| + trans_from_rot (|rot1| + |rot2|),
/// and the noisy steps are chained from the first reference pose.
struct RtrOdometryNoise {
    double rot_from_rot = 0.02;                              ///< rad / rad
    double rot_from_trans = 0.5 * std::numbers::pi / 180.0;  ///< rad / m
    double trans_from_trans = 0.02;                          ///< m / m
    double trans_from_rot = 0.005;                           ///< m / rad
};

/// Throws std::invalid_argument for negative or non-finite noise.
std::vector<Pose2> noisy_odometry_rtr(const std::vector<Pose2>& reference,
                                      const RtrOdometryNoise& noise, std::uint64_t seed);

}  // namespace monoscan::localization
