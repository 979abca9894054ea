#pragma once
// How far an estimated trajectory is from the reference, for the heading-correction runs
// (docs/flood.md): the estimate is anchored at the first reference pose (estimate and reference
// start together, as a run that starts at a known pose does; nothing is fitted afterwards).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "segment/wall_segments.hpp"

namespace monoscan::slam {

/// estimate re-expressed so that its first pose is reference_first: T * estimate[k] with
/// T = reference_first * estimate[0]^-1.
std::vector<Pose2> anchor_trajectory(const std::vector<Pose2>& estimate,
                                     const Pose2& reference_first);

struct TrajectoryError {
    double ate_rmse_m = 0.0;        ///< root mean square position error
    double heading_mean_deg = 0.0;  ///< mean |heading error|
    double heading_max_deg = 0.0;
    double final_position_m = 0.0;  ///< position error of the last pose
    int poses = 0;
};
/// Both in the same frame (anchor first). Sizes must agree (std::invalid_argument).
TrajectoryError trajectory_error(const std::vector<Pose2>& estimate,
                                 const std::vector<Pose2>& reference);

/// The direction (radians, modulo pi, in [-pi/2, pi/2)) of a true wall a-b as the mapped
/// walls show it: the length-weighted mean direction of the segments (segments[k] in the robot
/// frame of poses[k]) whose both ends lie within max_distance_m of the wall's line segment and
/// whose direction is within 20 degrees of the true wall's. nullopt when none is.
std::optional<double> mapped_wall_direction(
    const std::vector<Pose2>& poses, const std::vector<std::vector<segment::WallSegment>>& segments,
    const Eigen::Vector2d& a, const Eigen::Vector2d& b, double max_distance_m);

}  // namespace monoscan::slam
