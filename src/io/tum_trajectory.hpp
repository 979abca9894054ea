#pragma once
// TUM RGB-D trajectories (groundtruth.txt of every sequence, and the format of TUM's evaluation
// tools): one pose per line, "timestamp tx ty tz qx qy qz qw", the colour camera's optical
// centre and orientation in the motion-capture world; lines starting with '#' are comments.

#include <filesystem>
#include <vector>

#include "camera/floor_frame.hpp"

namespace monoscan::io {

/// The poses in file order. Throws monoscan::Error naming the file and line on a line without
/// 8 numbers, a timestamp not after the previous one, a quaternion of (near) zero length, or a
/// file without a pose.
std::vector<camera::StampedPose3> read_tum_trajectory(const std::filesystem::path& path);

}  // namespace monoscan::io
