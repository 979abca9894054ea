#include "localization/config.hpp"

#include <cmath>

#include "core/config_check.hpp"

namespace monoscan::localization {

namespace {
using config_check::non_negative;
using config_check::positive;
void require(bool ok, const char* field, const char* rule) {
    config_check::require(ok, "LocalizationConfig.", field, rule);
}
}  // namespace

void LocalizationConfig::validate() const {
    require(particles >= 1 && particles <= kMaxParticles, "particles", "must be in [1, 1000000]");
    require(non_negative(alpha1), "alpha1", "must be >= 0");
    require(non_negative(alpha2), "alpha2", "must be >= 0");
    require(non_negative(alpha3), "alpha3", "must be >= 0");
    require(non_negative(alpha4), "alpha4", "must be >= 0");
    require(positive(max_odom_jump_m), "max_odom_jump_m", "must be > 0");
    require(positive(max_odom_jump_rad), "max_odom_jump_rad", "must be > 0");
    require(beams >= 1, "beams", "must be >= 1");
    require(positive(sigma_hit_m), "sigma_hit_m", "must be > 0");
    require(non_negative(spread_sigma_gain), "spread_sigma_gain", "must be >= 0");
    require(non_negative(spread_sigma_max_m), "spread_sigma_max_m", "must be >= 0");
    require(z_hit > 0.0 && z_hit <= 1.0, "z_hit", "must be in (0, 1]");
    require(z_rand > 0.0 && z_rand <= 1.0, "z_rand", "must be in (0, 1]");
    require(positive(max_distance_m), "max_distance_m", "must be > 0");
    require(non_negative(free_ray_max_m), "free_ray_max_m", "must be >= 0");
    require(max_free_rays >= 0, "max_free_rays", "must be >= 0");
    require(positive(log_likelihood_scale), "log_likelihood_scale", "must be > 0");
    require(min_neff_ratio >= 0.0 && min_neff_ratio < 1.0, "min_neff_ratio", "must be in [0, 1)");
    require(resample_neff_fraction >= 0.0 && resample_neff_fraction <= 1.0,
            "resample_neff_fraction", "must be in [0, 1]");
    require(non_free_pose_weight > 0.0 && non_free_pose_weight <= 1.0, "non_free_pose_weight",
            "must be in (0, 1]");
    require(global_oversampling >= 1, "global_oversampling", "must be >= 1");
    require(static_cast<double>(global_oversampling) * particles <= 2e7,
            "global_oversampling x particles", "must be at most 2e7 (the global start's memory)");
    require(non_negative(init_sigma_xy_m), "init_sigma_xy_m", "must be >= 0");
    require(non_negative(init_sigma_theta_rad), "init_sigma_theta_rad", "must be >= 0");
    require(positive(cluster_bin_m), "cluster_bin_m", "must be > 0");
    require(positive(converged_spread_m), "converged_spread_m", "must be > 0");
}

}  // namespace monoscan::localization
