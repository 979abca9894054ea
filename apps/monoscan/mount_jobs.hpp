#pragma once
// The three ways of `monoscan mount` (cmd_mount.cpp registers its options and writes the
// result): the camera's mounting from depth images' floor planes, a chessboard on the floor, or
// (image row, distance) pairs, each printing what it fitted.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/camera_model.hpp"

namespace monoscan::cli {

struct MountOptions {
    std::filesystem::path camera;
    std::filesystem::path out;
    std::string from;
    std::vector<std::filesystem::path> depth;
    double depth_scale_m = 0.001;
    std::filesystem::path image;
    std::string board;
    double square_m = 0.0;
    std::vector<std::string> pairs;
    double column = NAN;
    bool dry_run = false;
};

/// "<label>: height .. m, pitch .. deg, roll .. deg" on stdout.
void print_mounting(const char* label, const CameraMounting& m);

/// --from depth: the mean of each depth image's floor-plane mounting (with the spread of
/// several). Throws monoscan::Error naming an image without floor, UsageError without --depth.
CameraMounting mounting_from_depth(const MountOptions& o, const CameraModel& cam, bool quiet);

/// --from board: the mounting of a chessboard lying on the floor in o.image.
CameraMounting mounting_from_board(const MountOptions& o, const CameraModel& cam);

/// --from pairs: the mounting fitted to (image row, distance) pairs in o.column (default cx).
CameraMounting mounting_from_pairs(const MountOptions& o, const CameraModel& cam);

}  // namespace monoscan::cli
