// `monoscan walls`: Manhattan heading correction along a run (Taylor et al., "Visual SLAM with
// cheap cameras" 5.2, "wall constraints alone", Fig. 8) against odometry alone (Fig. 5): the
// trajectories, their maps, and their errors against the reference poses and the true map.

#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/scan_sequence.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"
#include "mapping/map_agreement.hpp"
#include "segment/wall_segments.hpp"
#include "slam/manhattan_heading.hpp"
#include "slam/wall_run_metrics.hpp"
#include "walls_jobs.hpp"

namespace monoscan::cli {
namespace {
namespace fs = std::filesystem;

struct WallsOptions {
    fs::path log, dataset, scans, out, compare;
    std::string segments = "auto", odom_noise, frames, check_wall;
    std::uint64_t seed = 1;
    slam::ManhattanConfig heading;
    segment::WallConfig walls;
    double compare_radius_m = 4.0;
};

void run_walls(const WallsOptions& o, bool) {
    if (o.log.empty() == o.dataset.empty()) throw UsageError("give either --log or --dataset");
    if (!o.dataset.empty() && o.scans.empty()) throw UsageError("--dataset needs --scans");
    try {
        o.heading.validate();
        o.walls.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const io::ScanSequence seq = o.log.empty() ? io::read_dataset_sequence(o.dataset, o.scans)
                                               : io::read_carmen_sequence(o.log, 0.0);
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(seq.scans.size()));
    const WallsRun run =
        read_walls_run(seq, first, last, o.odom_noise, o.seed, o.segments, o.scans, o.walls);
    const std::vector<Pose2>& reference = run.reference;
    const std::vector<Pose2> odom = slam::anchor_trajectory(run.odometry, reference.front());
    std::vector<slam::HeadingCorrection> log;
    const std::vector<Pose2> walls = slam::correct_headings(odom, run.segments, o.heading, &log);

    mapping::MappingConfig mc;
    const io::LoadedMap truth = read_or_write_true_map(o.compare, seq, first, reference, mc, o.out);
    std::vector<Eigen::Vector2d> path;
    for (const Pose2& p : reference) path.emplace_back(p.x, p.y);
    nlohmann::json summary{{"source", seq.source},
                           {"scans", last - first},
                           {"segments", run.image ? "image" : "scan"}};
    std::cout << "walls: " << (last - first) << " scans, walls from the "
              << (run.image ? "image contour" : "scan points") << "\n"
              << "run        ATE m   heading mean/max deg   map agreement %   wall deg\n";
    int corrected = 0;
    for (const auto& c : log) corrected += c.applied;
    MapSheet sheet;  // maps.png: the true map beside each run's map
    sheet.add(truth.grid, o.compare.empty() ? "reference poses" : "true map");
    // The reference poses' run: the best these scans and segments can give (the floor of the
    // map agreement and of the mapped wall's direction).
    for (const auto& [name, poses] :
         {std::pair{std::string("odometry"), odom}, std::pair{std::string("walls"), walls},
          std::pair{std::string("reference"), reference}}) {
        const slam::TrajectoryError e = slam::trajectory_error(poses, reference);
        const mapping::OccupancyGrid grid =
            write_run_map(seq, first, poses, mc, o.out, "map-" + name);
        if (name != "reference" || !o.compare.empty()) sheet.add(grid, name);
        const mapping::MapAgreement a =
            mapping::map_agreement(grid, mc, truth.grid, truth.config, path, o.compare_radius_m);
        io::write_file_atomic(o.out / ("trajectory-" + name + ".csv"),
                              run_trajectory_csv(seq, first, poses));
        nlohmann::json j{
            {"ate_rmse_m", e.ate_rmse_m},           {"heading_mean_deg", e.heading_mean_deg},
            {"heading_max_deg", e.heading_max_deg}, {"final_position_m", e.final_position_m},
            {"map_agreement", a.fraction()},        {"map_cells_compared", a.compared}};
        const std::string wall_text = add_checked_wall(j, o.check_wall, poses, run.segments);
        summary[name] = j;
        std::cout << std::left << std::setw(10) << name << std::fixed << std::setprecision(3)
                  << std::setw(8) << e.ate_rmse_m << std::setprecision(2) << e.heading_mean_deg
                  << " / " << std::setw(17) << e.heading_max_deg << std::setw(18)
                  << 100.0 * a.fraction() << wall_text << "\n";
    }
    summary["frames_corrected"] = corrected;
    sheet.write(o.out / "maps.png");
    io::write_file_atomic(o.out / "summary.json", summary.dump(2) + "\n");
    std::cout << corrected << " of " << (last - first) << " frames corrected; wrote "
              << (o.out / "summary.json").string()
              << ", maps.png, trajectory-*.csv, map-*.{yaml,pgm,png}\n";
}

}  // namespace

void register_walls(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "walls", "Manhattan heading correction from wall segments against odometry alone");
    auto o = std::make_shared<WallsOptions>();
    cmd->add_option("--log", o->log, "CARMEN log (reference = its corrected laser poses)");
    cmd->add_option("--dataset", o->dataset, "dataset folder (odometry and truth in frames.csv)");
    cmd->add_option("--scans", o->scans, "folder with scans.jsonl (and walls.jsonl from flood)");
    cmd->add_option("--out", o->out, "output folder")->required();
    cmd->add_option("--segments", o->segments,
                    "walls from the image contour (walls.jsonl), the scan points, or auto")
        ->check(CLI::IsMember({"auto", "image", "scan"}))
        ->capture_default_str();
    cmd->add_option("--odom-noise", o->odom_noise,
                    "fraction,deg_per_m: odometry from the reference poses with this noise");
    cmd->add_option("--seed", o->seed, "odometry noise seed")->capture_default_str();
    cmd->add_option("--frames", o->frames, "scans A:B only");
    cmd->add_option("--compare", o->compare,
                    "true map (map_server YAML); default for a log: "
                    "the map of its reference poses");
    cmd->add_option("--compare-radius", o->compare_radius_m, "agreement within this of the path")
        ->capture_default_str();
    cmd->add_option("--check-wall", o->check_wall,
                    "x1,y1,x2,y2: report the direction the mapped walls give this true wall");
    cmd->add_option("--max-deviation", o->heading.max_deviation_deg,
                    "walls within this of an axis count, degrees")
        ->capture_default_str();
    cmd->add_option("--gain", o->heading.gain, "share of the mean deviation applied per frame")
        ->capture_default_str();
    cmd->add_option("--min-wall", o->heading.min_length_m, "shortest wall counted, metres")
        ->capture_default_str();
    cmd->callback([o, &global] {
        o->walls.min_length_m = o->heading.min_length_m;
        run_walls(*o, global.quiet);
    });
}

}  // namespace monoscan::cli
