#pragma once
// Odometry for each scan from a stream of timestamped odometry poses (CARMEN ODOM lines):
// linear interpolation between the two poses around each scan's stamp (heading along the
// shorter arc), the first / last pose before / after the stream.

#include <vector>

#include "core/pose2.hpp"

namespace monoscan::slam {

/// Poses of `stamps`-ordered odometry at each of `at`. Throws std::invalid_argument when
/// `stamps` is empty, its size differs from `poses`, or it is not non-decreasing.
std::vector<Pose2> interpolate_poses(const std::vector<double>& stamps,
                                     const std::vector<Pose2>& poses,
                                     const std::vector<double>& at);

/// True when some pose differs from the first (a stream that never moves carries no
/// odometry: the shared logs' ODOM lines are all zero).
bool poses_move(const std::vector<Pose2>& poses);

}  // namespace monoscan::slam
