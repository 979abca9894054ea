#pragma once
// The steps of `monoscan slam` (cmd_slam.cpp orchestrates them): the filter over the scans, the
// map along the trajectory it found, the written trajectory and map, the summary, and the
// errors against the reference poses.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "io/scan_sequence.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"
#include "slam/coreslam.hpp"
#include "slam/rbpf.hpp"
#include "slam_input.hpp"

namespace monoscan::cli {

/// What a SLAM run gives besides the filters' own state: the trajectory and the counts the
/// summary reports.
struct SlamRun {
    std::vector<Pose2> poses;  ///< one per scan: the best particle's (rbpf) or CoreSLAM's
    int jumps = 0, few = 0, corrected = 0;
    double largest_correction_rad = 0.0;
    bool contour_walls = false;  ///< --walls took each frame's walls from walls.jsonl
};
/// Runs `method` ("rbpf" or "coreslam") over the input's scans. With walls on (rbpf) and a
/// walls.jsonl in `scans_folder` (from `flood`), the walls of each frame's floor contour
/// (Taylor et al. 5.2), else lines through each scan's points. Throws monoscan::Error naming
/// the input and scan for a scan the filter refuses.
SlamRun run_slam_filter(const std::string& method, slam::GridSlam& rbpf, slam::CoreSlam& core,
                        const SlamInput& input, const std::filesystem::path& scans_folder,
                        bool walls, bool quiet);

/// The map of a trajectory: each scan inserted at its pose (log-odds), the grid grown once to
/// hold every beam (free beams reach range_max) rather than scan by scan.
mapping::OccupancyGrid map_along(const std::vector<io::PosedScan>& scans,
                                 const std::vector<Pose2>& poses, const mapping::MappingConfig& mc);

/// The trajectory's ATE (and the odometry's) and the heading error with both trajectories
/// started at the first reference pose.
void print_trajectory_errors(std::ostream& out, const std::vector<Pose2>& poses,
                             const std::vector<Pose2>& odometry,
                             const std::vector<Pose2>& reference);

/// The trajectory (<prefix>.csv: index, stamp, pose per scan) and the map's three files
/// (<prefix>.yaml/.pgm/.png), put into place together.
void write_slam_outputs(const std::filesystem::path& prefix,
                        const std::vector<io::PosedScan>& scans, const std::vector<Pose2>& poses,
                        const mapping::OccupancyGrid& grid, const mapping::MappingConfig& mc);

/// The summary lines of a run written to <prefix>.csv and <prefix>.yaml/.pgm/.png: what it
/// read, the warnings, the wall corrections (rbpf with walls), the time of `slam_s` (reading and
/// SLAM), the peak memory and the CPU time of the whole process so far.
void print_slam_summary(std::ostream& out, const std::string& method, const slam::RbpfConfig& rc,
                        const slam::GridSlam& rbpf, const SlamInput& input, const SlamRun& run,
                        const std::filesystem::path& prefix, double slam_s, double min_confidence);

/// `--compare`: the share of cells within `radius_m` of the path that agree with the map file.
void print_map_agreement(std::ostream& out, const mapping::OccupancyGrid& grid,
                         const mapping::MappingConfig& mc, const std::vector<Pose2>& poses,
                         const std::filesystem::path& compare, double radius_m);

/// CPU seconds of the process so far (user and system).
double process_cpu_seconds(long* peak_memory_kb = nullptr);

}  // namespace monoscan::cli
