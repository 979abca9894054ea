#pragma once
// The work of `monoscan drive` (cmd_drive.cpp registers its options): the true map, the drive
// on camera (or true) scans, and the path picture, path CSV and summary JSON (docs/spatial.md).

#include <cstdint>
#include <filesystem>
#include <string>

#include "commands.hpp"
#include "drive/config.hpp"

namespace monoscan::cli {

struct DriveOptions {
    std::string world;
    double minutes = 20.0;
    std::filesystem::path model;
    std::uint64_t seed = 1;
    double rate_hz = 4.0;
    /// 96 over a 320-pixel frame: one beam every 3.3 pixels, so a 2 cm chair leg is seen a
    /// metre away (with 48, lab's thin legs slipped between beams: docs/spatial.md).
    std::string columns = "96";
    std::string goals;  ///< "x,y;x,y;..."
    std::string scans = "camera";
    double memory_s = drive::DriveConfig{}.memory_s;
    double speckle_range_m = drive::DriveConfig{}.speckle_range_m;
    std::filesystem::path out;
};

/// Drives o.world for o.minutes on o.scans scans and writes o.out's files (with minutes 0 only
/// the true map). Throws monoscan::Error naming the world or model, UsageError for bad options.
void run_drive(const DriveOptions& o, const GlobalOptions& global);

}  // namespace monoscan::cli
