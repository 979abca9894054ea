#pragma once
// A sequence of range scans with the poses they were taken at, from either source the spatial
// commands (map, localize) accept: a CARMEN log (front laser; the FLASER pose is the laser's
// reference pose, the odometry fields are the robot's odometry) or a dataset folder plus the
// scans.jsonl that `monoscan scan` wrote for it (poses from the frame table).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"

namespace monoscan::io {

struct PosedScan {
    int index = 0;                   ///< frame index (dataset) or laser message index (log)
    RangeScan scan;                  ///< in the robot frame (T_robot_sensor = identity)
    std::optional<Pose2> reference;  ///< T_world_robot from ground truth / corrected poses
    std::optional<Pose2> odometry;   ///< wheel odometry pose
    int line = 0;                    ///< its line in ScanSequence::source (log or scans.jsonl)
    /// The scan's confidence (scans.jsonl `confidence`, CARMEN `# monoscan_confidence`), if any.
    std::optional<double> confidence;
};

struct ScanSequence {
    std::string source;  ///< the file or folder, for messages
    std::vector<PosedScan> scans;
};

/// FLASER (or ROBOTLASER1) scans of a CARMEN log; reference = the laser pose, odometry = the
/// robot pose fields. `max_range_override_m` > 0 replaces the log's maximum range.
ScanSequence read_carmen_sequence(const std::filesystem::path& log, double max_range_override_m);

/// `scans_dir`/scans.jsonl matched to `dataset_dir`'s frame table by frame index. Throws
/// monoscan::Error naming the file and line when a scan's frame is not in the table or is not
/// that frame (check_scan_is_of_frame).
ScanSequence read_dataset_sequence(const std::filesystem::path& dataset_dir,
                                   const std::filesystem::path& scans_dir);

struct FrameRecord;
struct ScanRecord;
struct Dataset;
/// Stamps alone do not tell two simulated datasets apart (both start at 0 s, 1 s, ...): the
/// scans.carmen that `monoscan scan` wrote beside scans.jsonl holds each scanned frame's pose
/// (truth, else odometry). Throws monoscan::Error naming scans.jsonl and the record's line when
/// a scan's frame is not in the dataset, and scans.carmen and the line when its
/// laser count differs from the scans' or a pose is not that frame's of `dataset` (1 mm, 1e-6
/// rad). Scan folders without scans.carmen are accepted as before.
void check_scans_match_dataset(const std::filesystem::path& scans_dir,
                               const std::vector<ScanRecord>& scans, const Dataset& dataset);
/// `monoscan scan` stamps each scan with its frame's stamp, so a scan whose stamp differs from
/// the frame of its index was made from another dataset (or the dataset was made again since):
/// scoring or mapping it against these frames would be silently wrong. Throws monoscan::Error
/// naming `scans_file` and the record's line (tolerance 1 microsecond).
void check_scan_is_of_frame(const ScanRecord& scan, const FrameRecord& frame,
                            const std::string& scans_file, const std::string& frames_file);

}  // namespace monoscan::io
