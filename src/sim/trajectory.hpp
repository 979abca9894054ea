#pragma once
// Robot trajectories for the simulator, one pose per frame: a scripted path through waypoints
// (turn in place, then drive straight, looping back to the first waypoint) and a random
// wander that uses the ground truth to keep clear of obstacles.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "sim/scene.hpp"

namespace monoscan::sim {

struct TrajectoryConfig {
    double rate_hz = 10.0;        ///< frames per second
    double speed_mps = 0.3;       ///< forward speed
    double turn_rate_rps = 0.8;   ///< turning speed, rad/s
    double robot_radius_m = 0.2;  ///< wander keeps this clearance (plus margin_m)
    double margin_m = 0.1;
    double lookahead_m = 0.5;     ///< wander turns when the way ahead is blocked within this
    double robot_height_m = 0.5;  ///< obstacles whose bottom is above this do not block
    void validate() const;        ///< throws std::invalid_argument naming the field
};

/// `frames` poses along the closed polyline through `waypoints` (at least two distinct points),
/// starting at the first waypoint facing the second.
std::vector<Pose2> waypoint_trajectory(const std::vector<Eigen::Vector2d>& waypoints,
                                       const TrajectoryConfig& config, int frames);

/// `frames` poses of a random wander from `start`: drive forward with a gently drifting
/// heading; turn in place toward the clearer side when the way ahead is blocked. Never enters
/// obstacles (clearance from Scene::distance_to_obstacle). Throws std::invalid_argument when
/// `start` is in collision.
std::vector<Pose2> wander_trajectory(const Scene& scene, const Pose2& start,
                                     const TrajectoryConfig& config, int frames,
                                     std::uint64_t seed);

}  // namespace monoscan::sim
