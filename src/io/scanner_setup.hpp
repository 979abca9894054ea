#pragma once
// The PixelLaser scanner as `monoscan scan` sets it up, for every program that scans: the CLI's
// commands (scan, eval), the ROS node and other front ends. A model file's beam count and range
// limits are the training's; a scan takes them from its own settings instead.

#include <filesystem>
#include <memory>
#include <string>

#include "core/camera_model.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::io {

struct ScannerSetup {
    int columns = 32;          ///< beams per scan; 0 = one per image column
    double range_min_m = 0.0;  ///< finite ranges below are invalid (NaN)
    double range_max_m = 5.0;  ///< beyond this a beam is +inf
};

/// Throws monoscan::Error naming `camera_source` (the file the camera came from, e.g.
/// dataset.yaml) when the camera is impossible or its horizon leaves no floor rows to search.
void check_camera_sees_floor(const CameraModel& camera, const std::string& camera_source);

/// A scanner for `model` on `camera` with the setup's beam count and range limits. Checks the
/// camera (check_camera_sees_floor) and the model's training image size against the camera's.
/// Throws monoscan::Error naming `model_path` (size mismatch) or `camera_source` (camera or
/// limits the scanner refuses).
std::unique_ptr<pipeline::PixelLaserScanner> make_pixellaser_scanner(
    pipeline::PixelLaserModel model, const std::filesystem::path& model_path,
    const CameraModel& camera, const std::string& camera_source, const ScannerSetup& setup);

}  // namespace monoscan::io
