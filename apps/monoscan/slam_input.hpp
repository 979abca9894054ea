#pragma once
// The inputs of `monoscan slam`: scans, the odometry at each and, where known, the reference
// poses, from a CARMEN log or a dataset folder with its scans, checked before any work.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "io/scan_sequence.hpp"

namespace monoscan::cli {

struct SlamInputOptions {
    std::filesystem::path log, dataset, scans;
    std::string frames;      ///< A:B
    std::string odom_noise;  ///< a1,a2_deg_per_m,a3,a4: odometry from the reference poses
    std::uint64_t noise_seed = 1;
    double max_extent_m = 5000.0;  ///< odometry beyond this is an input error
    /// Scans whose confidence (pipeline/scan_confidence.hpp) is under this are withheld; 0 = none.
    double min_confidence = 0.0;
    bool no_motion_check = false;  ///< camera scans that do not follow the odometry are used
};

struct SlamInput {
    std::string source;                   ///< the file, for messages
    std::vector<io::PosedScan> scans;     ///< the selected frames
    std::vector<Pose2> odometry;          ///< one per scan
    std::vector<Pose2> reference;         ///< one per scan, or empty when some scan has none
    std::string odometry_from;            ///< where the odometry came from, for the report
    bool laser_geometry_assumed = false;  ///< the log states no field of view / resolution
    /// One per scan: its confidence was under min_confidence, so its beams were made NaN (the
    /// filter moves it by odometry only and no map takes it), as map and localize skip it.
    std::vector<bool> withheld;
    int unconfident = 0;      ///< how many were withheld
    int with_confidence = 0;  ///< scans that carry a confidence at all (a laser's do not)
};

/// Reads and checks the input. A log's odometry comes from its ODOM lines when they move
/// (interpolated at each scan's stamp), else from the laser lines' odometry fields; when
/// neither moves the log has no odometry, which is an error unless odom_noise is given.
/// Scans under min_confidence are withheld (SlamInput::withheld). Throws monoscan::Error
/// naming the file (and scan) for bad input, UsageError for a bad odom_noise.
SlamInput read_slam_input(const SlamInputOptions& options);

}  // namespace monoscan::cli
