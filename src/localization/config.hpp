#pragma once
// Configuration of Monte Carlo localization: particle count, odometry motion model, likelihood
// field sensor model and resampling. Validate once with validate().

#include <cstdint>

namespace monoscan::localization {

struct LocalizationConfig {
    /// Memory and time limit: 1e6 particles are 32 MB and about a second per update of 60
    /// beams; 1e8 would be 3.2 GB and minutes per scan (a hang, as far as a robot can tell).
    static constexpr int kMaxParticles = 1000000;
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
    int beams = 60;             ///< beams used per scan, spread evenly over the valid ones
    double sigma_hit_m = 0.05;  ///< end point noise, added in quadrature to each beam's sigma
    /// While the particles are spread out (global localization), each particle stands for a
    /// region of poses, so its end points are off by more than sigma_hit: the sensor model's
    /// variance grows by (spread_sigma_gain * spread)^2, spread = the particles' weighted
    /// position standard deviation, at most spread_sigma_max_m. A converged cloud (spread of
    /// a few cm) keeps sigma_hit. 0 disables it.
    double spread_sigma_gain = 0.05;
    double spread_sigma_max_m = 0.3;  ///< cap of the added sigma, metres
    double z_hit = 0.95;              ///< weight of the Gaussian around the nearest obstacle
    double z_rand = 0.05;             ///< weight of the uniform part (outliers, unmapped objects)
    double max_distance_m = 2.0;      ///< the distance field saturates here, metres
    /// Beams with no return within range_max (+inf) say the ray is free: they are used when
    /// > 0, each ray checked up to min(range_max, this) metres by sphere tracing the distance
    /// field, with p = z_hit (1 - exp(-d_min^2 / 2 sigma_hit^2)) + z_rand for the ray's closest
    /// approach d_min to a surface (a ray through a wall is as unlikely as a missed end point).
    /// A camera scan cut to a few metres is mostly such beams; 0 ignores them (PR 6.4).
    double free_ray_max_m = 8.0;
    /// At most this many of a scan's chosen beams are free rays (evenly spread over them;
    /// 0 = no cap). A free ray costs about ten distance lookups against one for a hit. Off by
    /// default: on intel (60 deg, 4 m) a cap of 20 kept the accuracy, 15 lost the global
    /// start, 12 lost tracking.
    int max_free_rays = 0;
    /// Beams are not independent: each scan's log-likelihood is multiplied by this (< 1
    /// flattens the weights and keeps the particle set diverse).
    double log_likelihood_scale = 0.3;
    /// Adaptive tempering (annealed importance weights): when the scaled likelihood would cut
    /// the effective sample size below this fraction of its value before the update, the
    /// exponent is lowered until it does not. A likelihood far narrower than the spacing of
    /// the particles (global localization: 5000 particles over a building) would otherwise
    /// pick a handful of lucky particles in the wrong place; tempered, the evidence of several
    /// scans decides. It acts in tracking too, at a cost there (intel, seed 1: 3.6 cm and
    /// 0.68 deg mean error with it, 2.9 cm and 0.41 deg without); applying it only while the
    /// cloud is spread out is a candidate not yet measured on every seed. 0 disables it.
    double min_neff_ratio = 0.1;

    /// A robot stands in free space: a particle whose position is not in a free cell of the
    /// map (an obstacle, or unknown space the map never saw) has its weight multiplied by this
    /// at each update with beams. Without it nothing stops a cloud from drifting into the
    /// unknown cells around a small map, where end points can match the map's outer walls as
    /// well as inside it (the likelihood field scores end points only). Not tempered: it is a
    /// prior on the pose, not scan evidence. 1 disables it.
    double non_free_pose_weight = 0.05;

    /// Resample (low variance) when the effective sample size falls below this fraction of N.
    double resample_neff_fraction = 0.5;

    /// Global localization draws this many times `particles` uniform poses, and the first
    /// scan with beams resamples them down to `particles` (importance sampling of the start:
    /// 5000 particles over a 600 m^2 building leave well under one particle within 0.5 m and
    /// 10 degrees of the truth, a basin the likelihood field can pull in). 1 = plain uniform.
    /// 100: on intel (5000 particles) 10 of 10 seeds converge by scan 7, 9 of 10 with 10; in
    /// playpen (100 particles) 10 of 10 within 18 scans, 7 of 10 with 10 (docs/spatial.md).
    int global_oversampling = 100;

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
