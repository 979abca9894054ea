// `monoscan slam`: grid SLAM on laser or camera scans (docs/slam.md)

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/carmen.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/progress.hpp"
#include "io/scan_sequence.hpp"
#include "localization/odometry_noise.hpp"
#include "localization/trajectory_error.hpp"
#include "mapping/log_odds_update.hpp"
#include "mapping/map_agreement.hpp"
#include "slam/coreslam.hpp"
#include "slam/odometry_source.hpp"
#include "slam/rbpf.hpp"

namespace monoscan::cli {

namespace {

struct SlamOptions {
    std::filesystem::path log, dataset, scans, out, compare;
    std::string method = "rbpf", odom_noise, frames;
    slam::RbpfConfig rbpf;
    slam::CoreSlamConfig core;
    double map_resolution_m = 0.05, compare_radius_m = 4.0;
    std::uint64_t seed = 1, noise_seed = 0;
};

// The log's front-laser scans; odometry from ODOM lines when they move, else from the FLASER /
// ROBOTLASER1 odometry fields (the shared logs' ODOM lines are all zero).
io::ScanSequence read_log(const std::filesystem::path& path, std::string& odometry_from) {
    const io::CarmenLog log = io::read_carmen(path);
    io::ScanSequence seq{path.string(), {}};
    std::vector<double> stamps, odom_stamps;
    std::vector<Pose2> odom_poses;
    for (const io::CarmenLaser& l : log.lasers) {
        if (l.kind == io::CarmenLaser::Kind::kRear) continue;
        seq.scans.push_back(
            {static_cast<int>(seq.scans.size()), l.scan, l.laser_pose, l.robot_pose});
        stamps.push_back(l.scan.stamp);
    }
    if (seq.scans.empty()) throw Error(seq.source, 0, "no front laser scans in the log");
    for (const io::CarmenOdom& o : log.odometry)
        odom_stamps.push_back(o.timestamp), odom_poses.push_back(o.pose);
    std::vector<Pose2> from_lasers;
    for (const auto& s : seq.scans) from_lasers.push_back(*s.odometry);
    if (!odom_poses.empty() && slam::poses_move(odom_poses) &&
        std::is_sorted(odom_stamps.begin(), odom_stamps.end())) {
        const auto odom = slam::interpolate_poses(odom_stamps, odom_poses, stamps);
        for (std::size_t i = 0; i < odom.size(); ++i) seq.scans[i].odometry = odom[i];
        odometry_from = "ODOM lines";
    } else if (slam::poses_move(from_lasers)) {
        odometry_from = "the laser lines' odometry fields";
    } else {
        for (auto& s : seq.scans) s.odometry.reset();
        odometry_from = "";
    }
    const auto& p = log.params;
    if (!p.count("laser_front_laser_fov") && !p.count("laser_front_laser_resolution") &&
        log.lasers.front().kind == io::CarmenLaser::Kind::kFront)
        std::cout << "note: no PARAM laser_front_laser_fov / _resolution in the log: CARMEN's "
                     "180-degree laser is assumed (docs/slam.md)\n";
    return seq;
}

void run_slam(const SlamOptions& o, const GlobalOptions& global) {
    if (o.log.empty() == o.dataset.empty())
        throw UsageError("give either --log or --dataset (with --scans)");
    if (!o.dataset.empty() && o.scans.empty()) throw UsageError("--dataset needs --scans");
    if (o.method != "rbpf" && o.method != "coreslam")
        throw UsageError("--method must be rbpf or coreslam");
    slam::RbpfConfig rc = o.rbpf;
    slam::CoreSlamConfig cc = o.core;
    rc.seed = cc.seed = o.seed;
    mapping::MappingConfig mc;
    mc.resolution_m = o.map_resolution_m;
    try {
        rc.validate(), cc.validate(), mc.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const auto t0 = std::chrono::steady_clock::now();
    std::string odometry_from = "the frame table";
    io::ScanSequence seq = o.log.empty() ? io::read_dataset_sequence(o.dataset, o.scans)
                                         : read_log(o.log, odometry_from);
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(seq.scans.size()));
    std::vector<io::PosedScan> scans(seq.scans.begin() + first, seq.scans.begin() + last);
    bool have_reference = true;
    for (const auto& s : scans) have_reference = have_reference && s.reference;
    std::vector<Pose2> reference, odometry;
    for (const auto& s : scans)
        if (s.reference) reference.push_back(*s.reference);
    if (!o.odom_noise.empty()) {  // the benchmark's odometry: the reference poses, corrupted
        std::vector<double> v;
        std::stringstream ss(o.odom_noise);
        for (std::string item; std::getline(ss, item, ',');) v.push_back(std::atof(item.c_str()));
        if (v.size() != 4) throw UsageError("--odom-noise: expected a1,a2_deg_per_m,a3,a4");
        if (!have_reference)
            throw Error(seq.source, 0, "--odom-noise needs a reference pose for every scan");
        odometry = localization::noisy_odometry_rtr(
            reference,
            localization::RtrOdometryNoise{v[0], v[1] * std::numbers::pi / 180.0, v[2], v[3]},
            o.noise_seed ? o.noise_seed : o.seed);
        odometry_from = "the reference poses with --odom-noise";
    } else {
        for (const auto& s : scans) {
            if (!s.odometry)
                throw Error(seq.source, 0,
                            "the log has no odometry (no ODOM line or laser odometry field "
                            "moves); --odom-noise makes it from the reference poses");
            odometry.push_back(*s.odometry);
        }
    }
    for (std::size_t i = 0; i < odometry.size(); ++i)
        if (!(std::abs(odometry[i].x) <= rc.max_extent_m &&
              std::abs(odometry[i].y) <= rc.max_extent_m && std::isfinite(odometry[i].theta)))
            throw Error(seq.source, 0,
                        "scan " + std::to_string(scans[i].index) +
                            ": odometry pose is not finite or beyond " +
                            std::to_string(int(rc.max_extent_m)) + " m");

    slam::GridSlam rbpf(o.method == "rbpf" ? rc : slam::RbpfConfig{});
    slam::CoreSlam core(cc);
    std::vector<Pose2> poses;
    int jumps = 0, few = 0;
    io::Progress progress("slam", scans.size(), global.quiet);
    for (std::size_t i = 0; i < scans.size(); ++i) {
        progress.tick();
        try {
            if (o.method == "rbpf") {
                const slam::SlamUpdate u = rbpf.update(odometry[i], scans[i].scan);
                jumps += u.status == slam::SlamStatus::kOdometryJump;
                few += u.status == slam::SlamStatus::kFewBeams;
            } else {
                const slam::CoreSlamUpdate u = core.update(odometry[i], scans[i].scan);
                jumps += u.odometry_jump;
                few += !u.matched && i > 0;
            }
        } catch (const std::invalid_argument& e) {
            throw Error(seq.source, 0, "scan " + std::to_string(scans[i].index) + ": " + e.what());
        }
    }
    progress.finish();
    poses = o.method == "rbpf" ? rbpf.trajectory(rbpf.best_particle()) : core.trajectory();
    const double slam_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // The map of the best particle: its poses and the scans through the log-odds inserter.
    mapping::LogOddsInserter inserter(mc);
    mapping::OccupancyGrid grid = mapping::make_occupancy_grid(mc);
    std::ostringstream csv;
    csv << "index,stamp,x,y,theta\n" << std::setprecision(10);
    std::vector<Eigen::Vector2d> path;
    for (std::size_t i = 0; i < scans.size(); ++i) {
        inserter.insert(scans[i].scan, poses[i], grid);
        path.emplace_back(poses[i].x, poses[i].y);
        csv << scans[i].index << ',' << scans[i].scan.stamp << ',' << poses[i].x << ','
            << poses[i].y << ',' << poses[i].theta << '\n';
    }
    std::filesystem::path csv_path = o.out;
    csv_path += ".csv";
    io::write_file_atomic(csv_path, csv.str());
    io::write_occupancy_map(o.out, grid, mc);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::cout << "slam: " << scans.size() << " scans, " << o.method
              << (o.method == "rbpf" ? " with " + std::to_string(rc.particles) + " particles" : "")
              << ", odometry from " << odometry_from << "; wrote " << csv_path.string() << " and "
              << o.out.string() << ".yaml/.pgm/.png\n";
    if (jumps) std::cout << "warning: " << jumps << " odometry jumps skipped\n";
    if (few) std::cout << "warning: " << few << " scans with too few returns to match\n";
    std::cout << "time: " << std::fixed << std::setprecision(2) << slam_s << " s (reading and SLAM)"
              << ", peak memory " << usage.ru_maxrss / 1024 << " MB"
              << (o.method == "rbpf" ? ", resamplings " + std::to_string(rbpf.resample_count())
                                     : "")
              << '\n';
    if (have_reference) {
        const auto slam_ate = localization::absolute_trajectory_error(poses, reference);
        const auto odom_ate = localization::absolute_trajectory_error(odometry, reference);
        std::cout << std::setprecision(4) << "ATE RMSE: " << slam_ate.rmse_m << " m (max "
                  << slam_ate.max_m << " m); odometry alone " << odom_ate.rmse_m << " m\n";
    }
    if (!o.compare.empty()) {
        const io::LoadedMap truth = io::read_occupancy_map(o.compare);
        const auto a =
            mapping::map_agreement(grid, mc, truth.grid, truth.config, path, o.compare_radius_m);
        std::cout << std::setprecision(2) << "map agreement with " << o.compare.string() << ": "
                  << 100.0 * a.fraction() << " % of " << a.compared << " cells\n";
    }
}

}  // namespace

void register_slam(CLI::App& app, const GlobalOptions& global) {
    auto* cmd =
        app.add_subcommand("slam", "grid SLAM (particle filter or CoreSLAM-style) on scans");
    auto o = std::make_shared<SlamOptions>();
    cmd->add_option("--log", o->log, "CARMEN log (plain or .gz)");
    cmd->add_option("--dataset", o->dataset, "dataset folder (odometry and truth in frames.csv)");
    cmd->add_option("--scans", o->scans, "folder with scans.jsonl made by `monoscan scan`");
    cmd->add_option("--out", o->out, "output prefix: <prefix>.csv (trajectory), .yaml, .pgm, .png")
        ->required();
    cmd->add_option("--method", o->method, "rbpf (particle filter) or coreslam")
        ->capture_default_str();
    cmd->add_option("--particles", o->rbpf.particles, "particle count (rbpf)")
        ->capture_default_str();
    cmd->add_option("--beams", o->rbpf.match.beams, "returns matched per scan (rbpf)")
        ->capture_default_str();
    cmd->add_option("--likelihood-scale", o->rbpf.likelihood_scale,
                    "exponent of the scan likelihood (rbpf)")
        ->capture_default_str();
    cmd->add_option("--sigma-hit", o->rbpf.match.sigma_hit_m, "end point sigma, metres (rbpf)")
        ->capture_default_str();
    cmd->add_option("--proposal-step", o->rbpf.proposal_step_xy_m,
                    "spacing of the points the proposal is fitted to, metres (rbpf)")
        ->capture_default_str();
    cmd->add_option("--proposal-step-theta", o->rbpf.proposal_step_theta_rad,
                    "spacing of the points the proposal is fitted to, radians (rbpf)")
        ->capture_default_str();
    cmd->add_option("--fill-gap", o->rbpf.match.fill_gap_m,
                    "map points between neighbouring returns closer than this, metres (rbpf)")
        ->capture_default_str();
    cmd->add_option("--seed", o->seed, "random seed")->capture_default_str();
    cmd->add_option("--odom-noise", o->odom_noise,
                    "a1,a2_deg_per_m,a3,a4: make odometry from the reference poses with the "
                    "rot1-trans-rot2 noise model (the benchmark: 0.02,0.5,0.02,0.005)");
    cmd->add_option("--noise-seed", o->noise_seed, "seed of --odom-noise (0 = --seed)")
        ->capture_default_str();
    cmd->add_option("--frames", o->frames, "scans A:B only (0-based, like a Python slice)");
    cmd->add_option("--resolution", o->map_resolution_m, "cell size of the written map, metres")
        ->capture_default_str();
    cmd->add_option("--compare", o->compare, "true map (map_server YAML) to measure agreement");
    cmd->add_option("--compare-radius", o->compare_radius_m,
                    "agreement within this distance of the path, metres")
        ->capture_default_str();
    cmd->callback([o, &global] { run_slam(*o, global); });
}

}  // namespace monoscan::cli
