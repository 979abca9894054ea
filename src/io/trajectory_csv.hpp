#pragma once
// The trajectory CSV of the commands that estimate poses (`localize`, later `slam`;
// DESIGN.md): a header `index,stamp,x,y,theta`, then one row per scan in the map frame (metres,
// radians). `monoscan report --slam` reads it.

#include <filesystem>
#include <string>
#include <vector>

#include "core/pose2.hpp"

namespace monoscan::io {

struct TrajectoryRow {
    int index = 0;       ///< scan or frame index
    double stamp = 0.0;  ///< seconds
    Pose2 pose;          ///< T_map_robot
};

/// Throws monoscan::Error naming the file and line on a missing file, a wrong header, a row
/// without five fields or a number that is not finite.
std::vector<TrajectoryRow> read_trajectory_csv(const std::filesystem::path& path);

/// The file's text for `rows`: the header, then one row each, numbers with `digits` significant
/// digits (10 for `localize`; 15 for `slam`, whose stamps of 1e9 s keep 1e-5 s with them).
std::string trajectory_csv_text(const std::vector<TrajectoryRow>& rows, int digits);

}  // namespace monoscan::io
