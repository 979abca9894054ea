#include "slam_jobs.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <iomanip>
#include <map>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/progress.hpp"
#include "io/trajectory_csv.hpp"
#include "io/walls_jsonl.hpp"
#include "localization/trajectory_error.hpp"
#include "mapping/map_agreement.hpp"
#include "mapping/scan_cut.hpp"
#include "segment/wall_segments.hpp"
#include "slam/wall_run_metrics.hpp"

namespace monoscan::cli {

SlamRun run_slam_filter(const std::string& method, slam::GridSlam& rbpf, slam::CoreSlam& core,
                        const SlamInput& input, const std::filesystem::path& scans_folder,
                        bool walls, bool quiet) {
    const std::vector<io::PosedScan>& scans = input.scans;
    const std::vector<Pose2>& odometry = input.odometry;
    SlamRun run;
    // --walls on a dataset's scans from `flood`: the walls of each frame's floor contour
    // (walls.jsonl, Taylor et al. 5.2), else lines through each scan's points.
    std::map<int, std::vector<segment::WallSegment>> frame_walls;
    const std::filesystem::path walls_file = scans_folder / "walls.jsonl";
    run.contour_walls = walls && !scans_folder.empty() && std::filesystem::exists(walls_file);
    if (run.contour_walls)
        for (auto& w : io::read_walls_jsonl(walls_file))
            frame_walls[w.frame] = std::move(w.segments);
    const std::vector<segment::WallSegment> no_walls;
    io::Progress progress("slam", scans.size(), quiet);
    for (std::size_t i = 0; i < scans.size(); ++i) {
        progress.tick();
        try {
            if (method == "rbpf") {
                const auto w = frame_walls.find(scans[i].index);
                const slam::SlamUpdate u = rbpf.update(
                    odometry[i], scans[i].scan, Pose2(),
                    run.contour_walls ? (w != frame_walls.end() ? &w->second : &no_walls)
                                      : nullptr);
                run.jumps += u.status == slam::SlamStatus::kOdometryJump;
                run.few += u.status == slam::SlamStatus::kFewBeams && !input.withheld[i];
                run.corrected += u.walls_applied && u.wall_correction_max_rad > 0.0;
                run.largest_correction_rad =
                    std::max(run.largest_correction_rad, u.wall_correction_max_rad);
            } else {
                const slam::CoreSlamUpdate u = core.update(odometry[i], scans[i].scan);
                run.jumps += u.odometry_jump;
                run.few += !u.matched && i > 0 && !input.withheld[i];
            }
        } catch (const std::invalid_argument& e) {
            throw Error(input.source, 0,
                        "scan " + std::to_string(scans[i].index) + ": " + e.what());
        }
    }
    progress.finish();
    run.poses = method == "rbpf" ? rbpf.trajectory(rbpf.best_particle()) : core.trajectory();
    return run;
}

mapping::OccupancyGrid map_along(const std::vector<io::PosedScan>& scans,
                                 const std::vector<Pose2>& poses,
                                 const mapping::MappingConfig& mc) {
    mapping::LogOddsInserter inserter(mc);
    mapping::OccupancyGrid grid = mapping::make_occupancy_grid(mc);
    // Grown once to hold every beam (free beams reach range_max), not scan by scan: on intel
    // the regrowth of a 3700 x 3500 grid was most of this step.
    Eigen::Vector2d lo(poses[0].x, poses[0].y), hi = lo;
    for (std::size_t i = 0; i < scans.size(); ++i)
        for (std::size_t b = 0; b < scans[i].scan.size(); ++b)
            if (scans[i].scan.is_hit(b) || scans[i].scan.is_free(b)) {
                const double r =
                    scans[i].scan.is_hit(b) ? scans[i].scan.ranges[b] : scans[i].scan.range_max;
                const Eigen::Vector2d e = mapping::beam_end(scans[i].scan, b, poses[i], r);
                lo = lo.cwiseMin(e), hi = hi.cwiseMax(e);
            }
    grid.grow_to_include(lo, hi, mc.growth_margin_cells);
    for (std::size_t i = 0; i < scans.size(); ++i) inserter.insert(scans[i].scan, poses[i], grid);
    return grid;
}

void print_trajectory_errors(std::ostream& out, const std::vector<Pose2>& poses,
                             const std::vector<Pose2>& odometry,
                             const std::vector<Pose2>& reference) {
    const auto slam_ate = localization::absolute_trajectory_error(poses, reference);
    const auto odom_ate = localization::absolute_trajectory_error(odometry, reference);
    out << std::setprecision(4) << "ATE RMSE: " << slam_ate.rmse_m << " m (max " << slam_ate.max_m
        << " m); odometry alone " << odom_ate.rmse_m << " m\n";
    // Headings with both trajectories started at the first reference pose (nothing fitted).
    const auto heading = [&](const std::vector<Pose2>& est) {
        return slam::trajectory_error(slam::anchor_trajectory(est, reference.front()), reference);
    };
    const auto sh = heading(poses), oh = heading(odometry);
    out << "heading error: mean " << sh.heading_mean_deg << " deg (max " << sh.heading_max_deg
        << " deg); odometry alone " << oh.heading_mean_deg << " deg\n";
}

void write_slam_outputs(const std::filesystem::path& prefix,
                        const std::vector<io::PosedScan>& scans, const std::vector<Pose2>& poses,
                        const mapping::OccupancyGrid& grid, const mapping::MappingConfig& mc) {
    std::vector<io::TrajectoryRow> rows;
    for (std::size_t i = 0; i < scans.size(); ++i)
        rows.push_back({scans[i].index, scans[i].scan.stamp, poses[i]});
    std::filesystem::path csv_path = prefix;
    csv_path += ".csv";
    // The trajectory and the map's three files go into place together (docs/robustness.md): a
    // killed run leaves the earlier four, never a new trajectory beside an old map.
    io::AtomicFileSet files;
    io::add_occupancy_map(files, prefix, grid, mc);
    files.add_text(csv_path, io::trajectory_csv_text(rows, 15));  // stamps of 1e9 s to the us
    files.commit();
}

void print_slam_summary(std::ostream& out, const std::string& method, const slam::RbpfConfig& rc,
                        const slam::GridSlam& rbpf, const SlamInput& input, const SlamRun& run,
                        const std::filesystem::path& prefix, double slam_s, double min_confidence) {
    std::filesystem::path csv_path = prefix;
    csv_path += ".csv";
    long peak_kb = 0;
    const double cpu_s = process_cpu_seconds(&peak_kb);
    out << "slam: " << input.scans.size() << " scans, " << method
        << (method == "rbpf" ? " with " + std::to_string(rc.particles) + " particles" : "")
        << ", odometry from " << input.odometry_from << "; wrote " << csv_path.string() << " and "
        << prefix.string() << ".yaml/.pgm/.png\n";
    if (run.jumps) out << "warning: " << run.jumps << " odometry jumps skipped\n";
    if (input.with_confidence > 0)  // a laser log's scans carry no confidence: nothing to say
        out << "skipped " << input.unconfident << " scans under confidence " << min_confidence
            << " (odometry only, not mapped)\n";
    if (run.few) out << "warning: " << run.few << " scans with too few returns to match\n";
    if (rc.walls.enabled)
        out << "walls: headings corrected on " << run.corrected << " of " << input.scans.size()
            << " scans, at most " << std::setprecision(3)
            << run.largest_correction_rad * 180.0 / std::numbers::pi << " deg per scan"
            << (rbpf.wall_axis() ? "" : " (no wall long enough to set the axes)")
            << (run.contour_walls ? "; walls from walls.jsonl" : "; walls from the scans' points")
            << "\n";
    out << "time: " << std::fixed << std::setprecision(2) << slam_s << " s (reading and SLAM)"
        << ", peak memory " << peak_kb / 1024 << " MB"
        << (method == "rbpf" ? ", resamplings " + std::to_string(rbpf.resample_count()) : "")
        << ", cpu " << cpu_s << " s (all of the run)\n";
}

double process_cpu_seconds(long* peak_memory_kb) {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    if (peak_memory_kb) *peak_memory_kb = usage.ru_maxrss;
    return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void print_map_agreement(std::ostream& out, const mapping::OccupancyGrid& grid,
                         const mapping::MappingConfig& mc, const std::vector<Pose2>& poses,
                         const std::filesystem::path& compare, double radius_m) {
    std::vector<Eigen::Vector2d> path;
    for (const Pose2& p : poses) path.emplace_back(p.x, p.y);
    const io::LoadedMap truth = io::read_occupancy_map(compare);
    const auto a = mapping::map_agreement(grid, mc, truth.grid, truth.config, path, radius_m);
    out << std::setprecision(2) << "map agreement with " << compare.string() << ": "
        << 100.0 * a.fraction() << " % of " << a.compared << " cells\n";
}

}  // namespace monoscan::cli
