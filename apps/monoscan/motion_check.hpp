#pragma once
// `map`, `localize` and `slam` refuse camera scans that do not follow the robot's motion
// (pipeline/motion_agreement.hpp; docs/robustness.md, "Scans against the motion"): a camera
// file pitched 10 deg down from the truth makes every frame look fine and every range short.

#include <span>
#include <string>

#include <CLI/CLI.hpp>

#include "core/pose2.hpp"
#include "io/scan_sequence.hpp"

namespace monoscan::cli {

/// `--no-motion-check`: sets `skip`.
void add_motion_check_flag(CLI::App& cmd, bool& skip);

/// `poses[k]` is the pose the command places `scans[k]` at; scans under `min_confidence` are
/// left out, as the commands skip them. Throws monoscan::Error naming `source` when the scans
/// disagree with the poses (`pose_name` says which poses, for the message).
void require_scans_follow_motion(const std::string& source, std::span<const io::PosedScan> scans,
                                 std::span<const Pose2> poses, double min_confidence,
                                 const std::string& pose_name);
/// The same for scans [first, last) of `seq` at their reference poses (`gt`) or their odometry;
/// scans without that pose are left out.
void require_scans_follow_motion(const io::ScanSequence& seq, int first, int last, bool gt,
                                 double min_confidence);

}  // namespace monoscan::cli
