#include "walls_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "io/atomic_file.hpp"
#include "io/map_render.hpp"
#include "io/trajectory_csv.hpp"
#include "io/walls_jsonl.hpp"
#include "localization/odometry_noise.hpp"
#include "slam/wall_run_metrics.hpp"

namespace monoscan::cli {

std::vector<double> parse_wall_numbers(const std::string& text, const char* option, std::size_t n) {
    std::vector<double> v;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) {
        std::size_t used = 0;
        try {
            v.push_back(std::stod(item, &used));
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != item.size())
            throw UsageError(std::string(option) + ": '" + item + "' is not a number");
    }
    if (v.size() != n)
        throw UsageError(std::string(option) + ": expected " + std::to_string(n) + " numbers");
    return v;
}

WallsRun read_walls_run(const io::ScanSequence& seq, int first, int last,
                        const std::string& odom_noise, std::uint64_t seed,
                        const std::string& segments, const std::filesystem::path& scans,
                        const segment::WallConfig& walls) {
    WallsRun run;
    run.first = first;
    run.last = last;
    for (int i = first; i < last; ++i) {
        const io::PosedScan& s = seq.scans[static_cast<std::size_t>(i)];
        if (!s.reference)
            throw Error(seq.source, 0,
                        "scan " + std::to_string(s.index) + " has no reference pose");
        if (odom_noise.empty() && !s.odometry)
            throw Error(seq.source, 0,
                        "scan " + std::to_string(s.index) + " has no odometry (give --odom-noise)");
        run.reference.push_back(*s.reference);
        if (s.odometry) run.odometry.push_back(*s.odometry);
    }
    if (!odom_noise.empty()) {  // as `localize --odom-noise`
        const auto v = parse_wall_numbers(odom_noise, "--odom-noise", 2);
        run.odometry = localization::noisy_odometry(run.reference,
                                                    {v[0], v[1] * std::numbers::pi / 180.0}, seed);
    }
    // The walls of each frame: from the image contour (walls.jsonl) or the scan's points.
    run.image = segments == "image" || (segments == "auto" && !scans.empty() &&
                                        std::filesystem::exists(scans / "walls.jsonl"));
    std::map<int, std::vector<segment::WallSegment>> by_frame;
    if (run.image)
        for (auto& w : io::read_walls_jsonl(scans / "walls.jsonl"))
            by_frame[w.frame] = std::move(w.segments);
    for (int i = first; i < last; ++i) {
        const io::PosedScan& s = seq.scans[static_cast<std::size_t>(i)];
        run.segments.push_back(run.image ? by_frame[s.index]
                                         : segment::walls_from_scan(s.scan, walls).segments);
    }
    return run;
}

mapping::OccupancyGrid write_run_map(const io::ScanSequence& seq, int first,
                                     const std::vector<Pose2>& poses,
                                     const mapping::MappingConfig& mc,
                                     const std::filesystem::path& out, const std::string& name) {
    mapping::LogOddsInserter inserter(mc);
    mapping::OccupancyGrid grid = mapping::make_occupancy_grid(mc);
    for (std::size_t k = 0; k < poses.size(); ++k)
        inserter.insert(seq.scans[static_cast<std::size_t>(first) + k].scan, poses[k], grid);
    io::write_occupancy_map(out / name, grid, mc);
    return grid;
}

io::LoadedMap read_or_write_true_map(const std::filesystem::path& compare,
                                     const io::ScanSequence& seq, int first,
                                     const std::vector<Pose2>& reference,
                                     const mapping::MappingConfig& mc,
                                     const std::filesystem::path& out) {
    io::LoadedMap truth;
    if (!compare.empty()) {
        truth = io::read_occupancy_map(compare);
    } else {  // a log's reference poses are its corrected poses: their map is the reference
        truth.grid = write_run_map(seq, first, reference, mc, out, "map-reference");
        truth.config = mc;
    }
    return truth;
}

std::string run_trajectory_csv(const io::ScanSequence& seq, int first,
                               const std::vector<Pose2>& poses) {
    std::vector<io::TrajectoryRow> rows;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const io::PosedScan& s = seq.scans[static_cast<std::size_t>(first) + k];
        rows.push_back({s.index, s.scan.stamp, poses[k]});
    }
    return io::trajectory_csv_text(rows, 10);
}

std::string add_checked_wall(nlohmann::json& scores, const std::string& check_wall,
                             const std::vector<Pose2>& poses,
                             const std::vector<std::vector<segment::WallSegment>>& segments) {
    std::string wall_text = "-";
    if (!check_wall.empty()) {
        const auto w = parse_wall_numbers(check_wall, "--check-wall", 4);
        const Eigen::Vector2d wa(w[0], w[1]), wb(w[2], w[3]);
        const auto dir = slam::mapped_wall_direction(poses, segments, wa, wb, 0.5);
        const double truth_deg = std::atan2(wb.y() - wa.y(), wb.x() - wa.x()) / kDeg;
        scores["wall_true_deg"] = truth_deg;
        scores["wall_mapped_deg"] = dir ? nlohmann::json(*dir / kDeg) : nlohmann::json(nullptr);
        if (dir) wall_text = std::to_string(*dir / kDeg).substr(0, 6);
    }
    return wall_text;
}

void MapSheet::add(const mapping::OccupancyGrid& grid, const std::string& label) {
    cv::Mat image = io::render_grid(grid, 1);
    const int h = 400;
    cv::resize(image, image, {std::max(1, image.cols * h / std::max(1, image.rows)), h}, 0, 0,
               cv::INTER_NEAREST);
    cv::putText(image, label, {8, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.7, {0, 0, 255}, 2);
    cv::copyMakeBorder(image, image, 4, 4, 4, 4, cv::BORDER_CONSTANT, {255, 255, 255});
    panels_.push_back(image);
}

void MapSheet::write(const std::filesystem::path& file) const {
    cv::Mat sheet;
    cv::hconcat(panels_, sheet);
    io::write_image_atomic(file, sheet);
}

}  // namespace monoscan::cli
