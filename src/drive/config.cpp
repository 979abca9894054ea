#include "drive/config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/config_check.hpp"

namespace monoscan::drive {

namespace {
using config_check::non_negative;
using config_check::positive;
void require(bool ok, const char* field, const char* rule) {
    config_check::require(ok, "", field, rule);
}
}  // namespace

void DriveConfig::validate() const {
    require(positive(rate_hz), "rate_hz", "must be a positive number");
    require(non_negative(duration_s), "duration_s", "must be >= 0");
    require(positive(robot_radius_m), "robot_radius_m", "must be a positive number");
    require(positive(robot_height_m), "robot_height_m", "must be a positive number");
    require(non_negative(contact_release_m), "contact_release_m", "must be >= 0");
    require(non_negative(backoff_speed_mps), "backoff_speed_mps", "must be >= 0");
    require(non_negative(backoff_s), "backoff_s", "must be >= 0");
    require(non_negative(recovery_turn_min_rad), "recovery_turn_min_rad", "must be >= 0");
    require(std::isfinite(recovery_turn_max_rad) && recovery_turn_max_rad >= recovery_turn_min_rad,
            "recovery_turn_max_rad", "must be >= recovery_turn_min_rad");
    require(positive(goal_tolerance_m), "goal_tolerance_m", "must be a positive number");
    require(non_negative(wander_drift_rad), "wander_drift_rad", "must be >= 0");
    require(non_negative(memory_s), "memory_s", "must be >= 0");
    require(memory_beams >= 8, "memory_beams", "must be at least 8");
    require(stop_after_goals >= 0, "stop_after_goals", "must not be negative");
    require(non_negative(speckle_range_m), "speckle_range_m", "must be >= 0");
    require(non_negative(speckle_tolerance_m), "speckle_tolerance_m", "must be >= 0");
    try {
        avoidance.validate();
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("avoidance.") + e.what());
    }
}

void TrueMapConfig::validate() const {
    require(positive(resolution_m), "resolution_m", "must be a positive number");
    require(non_negative(margin_m), "margin_m", "must be >= 0");
    require(positive(below_height_m), "below_height_m", "must be a positive number");
}

}  // namespace monoscan::drive
