#pragma once
// Configuration of the planning module: costmap inflation, A* step costs and the reactive
// obstacle avoidance. Validate once with validate().

namespace monoscan::planning {

struct PlanningConfig {
    // Costmap (from an occupancy grid, cells classified by the mapping thresholds).
    double robot_radius_m = 0.2;    ///< cells closer than this to an obstacle are not traversable
    double safety_margin_m = 0.15;  ///< beyond the radius, a band of this width costs extra
    /// Extra cost per metre at the inner edge of the safety band, falling linearly to 0 at
    /// its outer edge (so paths keep away from walls when they can).
    double inflation_cost = 5.0;
    bool unknown_is_obstacle = true;  ///< unknown cells are not traversable (not inflated)

    // Reactive obstacle avoidance (PixelLaser 3.4: wander using only the scans).
    double max_speed_mps = 0.3;     ///< forward speed with a clear path
    double max_turn_rps = 1.0;      ///< turn rate limit, rad/s
    double stop_distance_m = 0.45;  ///< obstacle in the path closer than this: stop and turn
    double slow_distance_m = 1.2;   ///< obstacles closer than this slow the robot down
    double goal_gain = 1.0;         ///< turn rate per radian of goal bearing, 1/s

    /// Throws std::invalid_argument naming the first bad field.
    void validate() const;
};

}  // namespace monoscan::planning
