#pragma once
// Reactive obstacle avoidance from one range scan (PixelLaser 3.4: the robot wandered for
// twenty minutes using only the camera's scans). The robot's path is the corridor of its
// width (radius + margin) straight ahead; the nearest obstacle in that corridor sets the
// speed (full beyond slow_distance, zero at stop_distance), and the robot turns away from the
// nearest obstacle on either side of the forward sector, or towards the side with more room
// when it must stop. Without obstacles it turns towards an optional goal bearing.

#include "core/range_scan.hpp"
#include "planning/config.hpp"

namespace monoscan::planning {

struct VelocityCommand {
    double linear_mps = 0.0;   ///< forward speed
    double angular_rps = 0.0;  ///< turn rate, counter-clockwise positive
    bool blocked = false;      ///< an obstacle is closer than stop_distance in the path
};

/// `scan` is in the robot frame (bearing 0 = forward). `goal_bearing_rad` is the direction to
/// head for when free (0 = straight on). NaN beams are ignored; +inf beams are free.
VelocityCommand avoid_obstacles(const RangeScan& scan, const PlanningConfig& config,
                                double goal_bearing_rad = 0.0);

}  // namespace monoscan::planning
