#pragma once
// Configuration of Monte Carlo localization: particle count, odometry motion model, likelihood
// field sensor model and resampling. Validate once with validate().

#include <cstdint>

namespace monoscan::localization {

struct LocalizationConfig {
    int particles = 500;  ///< particle count (constant; KLD sampling is not implemented)

    // Odometry motion model (Probabilistic Robotics table 5.6), dimensionless variances.
    double alpha1 = 0.05;   ///< rotation noise from rotation, rad^2 / rad^2
    double alpha2 = 0.005;  ///< rotation noise from translation, rad^2 / m^2
    double alpha3 = 0.01;   ///< translation noise from translation, m^2 / m^2
    double alpha4 = 0.005;  ///< translation noise from rotation, m^2 / rad^2
    /// Odometry steps longer than this (metres) or turning more (radians) are jumps: the filter
    /// skips the motion and reports UpdateStatus::kOdometryJump.
    double max_odom_jump_m = 2.0;
    double max_odom_jump_rad = 1.5;

    // Likelihood field (Probabilistic Robotics 6.4).
    int beams = 60;               ///< beams used per scan, spread evenly over the valid ones
    double sigma_hit_m = 0.05;    ///< end point noise, added in quadrature to each beam's sigma
    double z_hit = 0.95;          ///< weight of the Gaussian around the nearest obstacle
    double z_rand = 0.05;         ///< weight of the uniform part (outliers, unmapped objects)
    double max_distance_m = 2.0;  ///< the distance field saturates here, metres
    /// Beams are not independent: each scan's log-likelihood is multiplied by this (< 1
    /// flattens the weights and keeps the particle set diverse).
    double log_likelihood_scale = 0.3;

    /// Resample (low variance) when the effective sample size falls below this fraction of N.
    double resample_neff_fraction = 0.5;

    // Initial spread for tracking (initialize_pose).
    double init_sigma_xy_m = 0.1;
    double init_sigma_theta_rad = 0.05;

    /// Pose estimate: weighted mean of the densest cluster of particles in bins of this size.
    double cluster_bin_m = 0.5;
    /// The filter counts as converged when the particles' weighted position spread (standard
    /// deviation, metres) is below this.
    double converged_spread_m = 0.3;

    std::uint64_t seed = 1;  ///< random seed: the same seed gives the same run

    /// Throws std::invalid_argument naming the first bad field.
    void validate() const;
};

}  // namespace monoscan::localization
