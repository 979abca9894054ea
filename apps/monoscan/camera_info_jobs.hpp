#pragma once
// The work of `monoscan camera-info` (cmd_camera_info.cpp registers its options): the range
// table of a mounted camera's image rows, its cutoff, and the table drawn as a PNG plot.

#include <cmath>
#include <filesystem>

namespace monoscan::cli {

struct CameraInfoOptions {
    std::filesystem::path camera;
    double cell_m = 0.05;
    double sigma_px = 1.0;
    double column = NAN;
    int step = 10;
    double max_range_m = 10.0;
    std::filesystem::path plot;
};

/// Prints the camera, its horizon, the range table and the cutoff; draws o.plot when given.
/// Throws monoscan::Error naming the camera file when it sees no floor, UsageError for bad
/// options.
void run_camera_info(const CameraInfoOptions& o);

}  // namespace monoscan::cli
