#include "slam/config.hpp"

#include <string>

#include "core/config_check.hpp"

namespace monoscan::slam {

namespace {
using config_check::non_negative;
using config_check::positive;
}  // namespace

void ScanMatchConfig::validate() const {
    auto require = [](bool ok, const char* field, const char* rule) {
        config_check::require(ok, "ScanMatchConfig.", field, rule);
    };
    require(positive(resolution_m), "resolution_m", "must be > 0");
    require(positive(max_distance_m) && max_distance_m >= resolution_m &&
                max_distance_m <= 7 * resolution_m,
            "max_distance_m", "must be between 1 and 7 cells");
    require(beams >= 1 && beams <= 100000, "beams", "must be in [1, 100000]");
    require(positive(max_range_m), "max_range_m", "must be > 0");
    require(positive(sigma_hit_m), "sigma_hit_m", "must be > 0");
    require(z_hit > 0.0 && z_hit <= 1.0, "z_hit", "must be in (0, 1]");
    require(z_rand > 0.0 && z_rand <= 1.0, "z_rand", "must be in (0, 1]");
    require(positive(step_xy_m), "step_xy_m", "must be > 0");
    require(positive(step_theta_rad), "step_theta_rad", "must be > 0");
    require(refinements >= 0 && refinements <= 30, "refinements", "must be in [0, 30]");
    require(max_iterations >= 0, "max_iterations", "must be >= 0");
    require(non_negative(fill_gap_m), "fill_gap_m", "must be >= 0");
    require(min_beams >= 1, "min_beams", "must be >= 1");
}

void MotionNoise::validate(const char* prefix) const {
    auto require = [prefix](bool ok, const char* field) {
        config_check::require(ok, prefix, field, "must be >= 0");
    };
    require(non_negative(rot_from_rot), "rot_from_rot");
    require(non_negative(rot_from_trans), "rot_from_trans");
    require(non_negative(trans_from_trans), "trans_from_trans");
    require(non_negative(trans_from_rot), "trans_from_rot");
}

void RbpfConfig::validate() const {
    auto require = [](bool ok, const char* field, const char* rule) {
        config_check::require(ok, "RbpfConfig.", field, rule);
    };
    require(particles >= 1 && particles <= 10000, "particles", "must be in [1, 10000]");
    match.validate();
    motion.validate("RbpfConfig.motion.");
    require(positive(likelihood_scale), "likelihood_scale", "must be > 0");
    require(positive(proposal_step_xy_m), "proposal_step_xy_m", "must be > 0");
    require(positive(proposal_step_theta_rad), "proposal_step_theta_rad", "must be > 0");
    require(resample_neff_fraction >= 0.0 && resample_neff_fraction <= 1.0,
            "resample_neff_fraction", "must be in [0, 1]");
    require(positive(max_odom_jump_m), "max_odom_jump_m", "must be > 0");
    require(positive(max_odom_jump_rad), "max_odom_jump_rad", "must be > 0");
    require(positive(max_extent_m), "max_extent_m", "must be > 0");
    walls.validate();
}

void CoreSlamConfig::validate() const {
    auto require = [](bool ok, const char* field, const char* rule) {
        config_check::require(ok, "CoreSlamConfig.", field, rule);
    };
    require(positive(resolution_m), "resolution_m", "must be > 0");
    require(positive(hole_width_m) && hole_width_m >= 2 * resolution_m, "hole_width_m",
            "must be >= two cells");
    require(quality >= 1 && quality <= 256, "quality", "must be in [1, 256]");
    require(positive(max_range_m), "max_range_m", "must be > 0");
    require(beams >= 1 && beams <= 100000, "beams", "must be in [1, 100000]");
    require(positive(sigma_xy_m), "sigma_xy_m", "must be > 0");
    require(positive(sigma_theta_rad), "sigma_theta_rad", "must be > 0");
    require(iterations >= 0 && iterations <= 1000000, "iterations", "must be in [0, 1e6]");
    require(failures_before_halving >= 1, "failures_before_halving", "must be >= 1");
    require(positive(max_odom_jump_m), "max_odom_jump_m", "must be > 0");
    require(positive(max_odom_jump_rad), "max_odom_jump_rad", "must be > 0");
    require(positive(max_extent_m), "max_extent_m", "must be > 0");
}

}  // namespace monoscan::slam
