#pragma once
// The steps of `monoscan walls` (cmd_walls.cpp orchestrates them): the run's poses and wall
// segments, each trajectory's map and scores, and the sheet of maps.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/pose2.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/scan_sequence.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"
#include "segment/wall_segments.hpp"

namespace monoscan::cli {

/// Exactly n comma-separated numbers of `option`; UsageError naming it otherwise.
std::vector<double> parse_wall_numbers(const std::string& text, const char* option, std::size_t n);

/// Scans [first, last) of a run with what `walls` needs of each: the reference pose, the
/// odometry (the sequence's, or with `odom_noise` "fraction,deg_per_m" made from the reference
/// poses as `localize --odom-noise`) and the wall segments (from the image contour,
/// <scans>/walls.jsonl, or the scan's points; `segments` is "image", "scan" or "auto").
struct WallsRun {
    int first = 0, last = 0;
    std::vector<Pose2> reference, odometry;
    std::vector<std::vector<segment::WallSegment>> segments;
    bool image = false;  ///< segments from the image contour
};
/// Throws monoscan::Error naming the sequence when a scan lacks a reference pose or odometry.
WallsRun read_walls_run(const io::ScanSequence& seq, int first, int last,
                        const std::string& odom_noise, std::uint64_t seed,
                        const std::string& segments, const std::filesystem::path& scans,
                        const segment::WallConfig& walls);

/// The map of the run's scans at `poses` (log-odds), written as <out>/<name>.{yaml,pgm,png}.
mapping::OccupancyGrid write_run_map(const io::ScanSequence& seq, int first,
                                     const std::vector<Pose2>& poses,
                                     const mapping::MappingConfig& mc,
                                     const std::filesystem::path& out, const std::string& name);

/// The map the runs are scored against: `compare`'s map_server map, else (a log's reference
/// poses are its corrected poses) the map of the reference poses, written as
/// <out>/map-reference.{yaml,pgm,png}.
io::LoadedMap read_or_write_true_map(const std::filesystem::path& compare,
                                     const io::ScanSequence& seq, int first,
                                     const std::vector<Pose2>& reference,
                                     const mapping::MappingConfig& mc,
                                     const std::filesystem::path& out);

/// The trajectory CSV of the run's scans at `poses`.
std::string run_trajectory_csv(const io::ScanSequence& seq, int first,
                               const std::vector<Pose2>& poses);

/// --check-wall "x1,y1,x2,y2" ("" = none): the true wall's direction and the one the walls
/// mapped at `poses` give it (null when none), as wall_true_deg and wall_mapped_deg into
/// `scores`. Returns the mapped direction in degrees for the table, "-" when there is none.
std::string add_checked_wall(nlohmann::json& scores, const std::string& check_wall,
                             const std::vector<Pose2>& poses,
                             const std::vector<std::vector<segment::WallSegment>>& segments);

/// maps.png: maps side by side at one height, each named.
class MapSheet {
  public:
    void add(const mapping::OccupancyGrid& grid, const std::string& label);
    void write(const std::filesystem::path& file) const;

  private:
    std::vector<cv::Mat> panels_;
};

}  // namespace monoscan::cli
