#pragma once
// Configuration of the slam module: the scan likelihood and scan matcher the particle filter
// and the CoreSLAM-style mapper use, the particle filter itself, and the CoreSLAM-style mapper.
// Validate once with validate(); each throws std::invalid_argument naming the field.

#include <cstdint>
#include <numbers>

#include "slam/manhattan_heading.hpp"

namespace monoscan::slam {

/// The scan likelihood against a particle's map (slam/scan_matcher.hpp) and the hill climb
/// that maximises it.
struct ScanMatchConfig {
    double resolution_m = 0.05;    ///< cell size of the particles' distance maps
    double max_distance_m = 0.3;   ///< the distance field saturates here, 1 to 7 cells
    int beams = 90;                ///< beams matched per scan, spread evenly over the returns
    double max_range_m = 30.0;     ///< returns further than this are not matched nor mapped
    double sigma_hit_m = 0.05;     ///< end point noise, added in quadrature to each beam's sigma
    double z_hit = 0.9;            ///< weight of the Gaussian around the nearest mapped point
    double z_rand = 0.1;           ///< weight of the uniform part (unmapped or moving things)
    double step_xy_m = 0.1;        ///< first step of the hill climb, metres
    double step_theta_rad = 0.05;  ///< first step of the hill climb, radians
    int refinements = 6;           ///< times the hill climb halves its steps before it stops
    int max_iterations = 120;      ///< bound on hill climb steps per scan
    /// The map gets a point every cell on the segment between the end points of two
    /// neighbouring returns closer than this (metres; 0 = end points only): a wall seen at a
    /// grazing angle or far away is otherwise a row of dots a beam spacing apart, between which
    /// later scans' end points read a distance that is not there.
    double fill_gap_m = 0.3;
    /// A scan with fewer usable returns than this is not matched (the motion model alone
    /// moves the particles) but still weighted and mapped.
    int min_beams = 8;

    void validate() const;
};

/// The odometry motion model in the standard deviation form of the noise model
/// (rotate-translate-rotate): sd_rot = rot_from_rot |rot| + rot_from_trans |trans|,
/// sd_trans = trans_from_trans |trans| + trans_from_rot (|rot1| + |rot2|).
struct MotionNoise {
    double rot_from_rot = 0.02;                              ///< rad / rad
    double rot_from_trans = 0.5 * std::numbers::pi / 180.0;  ///< rad / m
    double trans_from_trans = 0.02;                          ///< m / m
    double trans_from_rot = 0.005;                           ///< m / rad
    void validate(const char* prefix) const;
};

struct RbpfConfig {
    int particles = 30;
    ScanMatchConfig match;
    /// The motion model the particles are drawn from before scan matching (Grisetti et al.
    /// 2007 eq. 8: the proposal is the scan-matched likelihood times this prior).
    MotionNoise motion;
    /// Beams are not independent: the scan log-likelihood is multiplied by this for the
    /// importance weights and the proposal (GMapping divides it by its "gain", 3).
    double likelihood_scale = 0.3;
    /// Points sampled around the scan-matched pose to fit the Gaussian proposal (Grisetti et al.
    /// 2007 IV-A, eqs. 12-17): a cross of +-step on each axis, twice, plus the centre.
    double proposal_step_xy_m = 0.02;
    double proposal_step_theta_rad = 0.01;
    /// Selective resampling (Grisetti et al. 2007 IV-B): when N_eff < this fraction of N.
    double resample_neff_fraction = 0.5;
    /// Odometry steps longer than this or turning more are jumps: the motion is skipped.
    double max_odom_jump_m = 5.0;
    double max_odom_jump_rad = 2.5;  ///< net turn (rot1 + rot2)
    /// Points further than this from the first pose are not mapped (bounds memory on bad
    /// input); poses beyond it are rejected as input errors.
    double max_extent_m = 5000.0;
    std::uint64_t seed = 1;  ///< the same seed gives the same run (any thread count)
    /// Taylor et al. 5.2's Manhattan heading correction per particle (off by default).
    RbpfWallConfig walls;

    void validate() const;
};

/// The CoreSLAM-style single-hypothesis mapper (Steux & El Hamzaoui 2010, tinySLAM).
struct CoreSlamConfig {
    double resolution_m = 0.05;  ///< map cell size
    double hole_width_m = 0.6;   ///< width of the V-shaped "hole" drawn around each end point
    int quality = 50;            ///< blending of a new scan into the map, of 256
    double max_range_m = 30.0;   ///< returns further than this are not used
    int beams = 180;             ///< returns used per scan, spread evenly
    /// Randomised search around the odometry pose (random-mutation hill climbing). The widths
    /// of BreezySLAM's defaults diverge at the shared logs' scan spacing (about 0.6 m and
    /// 15 degrees between scans); these are tuned to it.
    double sigma_xy_m = 0.15;
    double sigma_theta_rad = 6.0 * std::numbers::pi / 180.0;
    int iterations = 1200;             ///< candidate poses tried per scan
    int failures_before_halving = 40;  ///< consecutive misses that halve the widths
    double max_odom_jump_m = 5.0;
    double max_odom_jump_rad = 2.5;  ///< net turn (rot1 + rot2)
    double max_extent_m = 5000.0;
    std::uint64_t seed = 1;

    void validate() const;
};

}  // namespace monoscan::slam
