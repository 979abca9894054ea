#include "planning/config.hpp"

#include <cmath>

#include "core/config_check.hpp"

namespace monoscan::planning {

namespace {
using config_check::non_negative;
void require(bool ok, const char* field, const char* rule) {
    config_check::require(ok, "PlanningConfig.", field, rule);
}
}  // namespace

void PlanningConfig::validate() const {
    require(non_negative(robot_radius_m), "robot_radius_m", "must be >= 0");
    require(non_negative(safety_margin_m), "safety_margin_m", "must be >= 0");
    require(non_negative(inflation_cost), "inflation_cost", "must be >= 0");
    require(max_speed_mps > 0.0 && std::isfinite(max_speed_mps), "max_speed_mps", "must be > 0");
    require(max_turn_rps > 0.0 && std::isfinite(max_turn_rps), "max_turn_rps", "must be > 0");
    require(stop_distance_m > 0.0, "stop_distance_m", "must be > 0");
    require(slow_distance_m > stop_distance_m, "slow_distance_m", "must exceed stop_distance_m");
    require(non_negative(goal_gain), "goal_gain", "must be >= 0");
}

}  // namespace monoscan::planning
