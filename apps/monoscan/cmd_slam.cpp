// `monoscan slam`: grid SLAM on laser or camera scans (docs/slam.md)

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/pose2.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"
#include "motion_check.hpp"
#include "pipeline/scan_confidence.hpp"
#include "slam/coreslam.hpp"
#include "slam/rbpf.hpp"
#include "slam_input.hpp"
#include "slam_jobs.hpp"

namespace monoscan::cli {

namespace {

struct SlamOptions {
    SlamInputOptions input;
    std::filesystem::path out, compare;
    std::string method = "rbpf";
    slam::RbpfConfig rbpf;
    slam::CoreSlamConfig core;
    double map_resolution_m = 0.05, compare_radius_m = 4.0;
    /// Scans under this confidence are withheld (pipeline/scan_confidence.hpp).
    double min_confidence = pipeline::ScanConfidenceConfig{}.min_confidence;
    std::uint64_t seed = 1, noise_seed = 0;
};

void run_slam(const SlamOptions& o, const GlobalOptions& global) {
    if (o.method != "rbpf" && o.method != "coreslam")
        throw UsageError("--method must be rbpf or coreslam");
    if (o.rbpf.walls.enabled && o.method != "rbpf") throw UsageError("--walls needs --method rbpf");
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
    SlamInputOptions in = o.input;
    in.noise_seed = o.noise_seed ? o.noise_seed : o.seed;
    in.max_extent_m = rc.max_extent_m;
    in.min_confidence = o.min_confidence;
    const SlamInput input = read_slam_input(in);
    const std::vector<io::PosedScan>& scans = input.scans;
    if (input.laser_geometry_assumed)
        std::cout << "note: no PARAM laser_front_laser_fov / _resolution in the log: CARMEN's "
                     "180-degree laser is assumed (docs/slam.md)\n";
    slam::GridSlam rbpf(o.method == "rbpf" ? rc : slam::RbpfConfig{});
    slam::CoreSlam core(cc);
    const SlamRun run =
        run_slam_filter(o.method, rbpf, core, input, o.input.scans, rc.walls.enabled, global.quiet);
    const std::vector<Pose2>& poses = run.poses;
    const double slam_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // The map of the best particle: its poses and the scans through the log-odds inserter.
    const mapping::OccupancyGrid grid = map_along(scans, poses, mc);
    write_slam_outputs(o.out, scans, poses, grid, mc);
    print_slam_summary(std::cout, o.method, rc, rbpf, input, run, o.out, slam_s, o.min_confidence);
    if (!input.reference.empty())
        print_trajectory_errors(std::cout, poses, input.odometry, input.reference);
    if (!o.compare.empty())
        print_map_agreement(std::cout, grid, mc, poses, o.compare, o.compare_radius_m);
}

}  // namespace

void register_slam(CLI::App& app, const GlobalOptions& global) {
    auto* cmd =
        app.add_subcommand("slam", "grid SLAM (particle filter or CoreSLAM-style) on scans");
    auto o = std::make_shared<SlamOptions>();
    cmd->add_option("--log", o->input.log, "CARMEN log (plain or .gz)");
    cmd->add_option("--dataset", o->input.dataset,
                    "dataset folder (odometry and truth in frames.csv)");
    cmd->add_option("--scans", o->input.scans, "folder with scans.jsonl made by `monoscan scan`");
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
    cmd->add_flag("--walls", o->rbpf.walls.enabled,
                  "Manhattan heading correction per particle from the scans' wall segments "
                  "(Taylor et al. 5.2; rbpf)");
    cmd->add_option("--wall-max-step", o->rbpf.walls.max_correction_deg,
                    "--walls: largest heading change per particle and scan, degrees")
        ->capture_default_str()
        ->check(in_range(0.001, 45));
    cmd->add_option("--wall-gain", o->rbpf.walls.heading.gain,
                    "--walls: share of the walls' mean deviation applied per scan")
        ->capture_default_str()
        ->check(in_range(0.001, 1));
    cmd->add_option("--seed", o->seed, "random seed")->capture_default_str();
    cmd->add_option("--odom-noise", o->input.odom_noise,
                    "a1,a2_deg_per_m,a3,a4: make odometry from the reference poses with the "
                    "rot1-trans-rot2 noise model (the benchmark: 0.02,0.5,0.02,0.005)");
    cmd->add_option("--noise-seed", o->noise_seed, "seed of --odom-noise (0 = --seed)")
        ->capture_default_str();
    cmd->add_option("--frames", o->input.frames, "scans A:B only (0-based, like a Python slice)");
    cmd->add_option("--resolution", o->map_resolution_m, "cell size of the written map, metres")
        ->capture_default_str();
    add_motion_check_flag(*cmd, o->input.no_motion_check);
    cmd->add_option("--min-confidence", o->min_confidence,
                    "scans whose confidence (scans.jsonl, CARMEN comment) is under this move the "
                    "particles by odometry only and are not mapped; 0 = use all")
        ->capture_default_str()
        ->check(in_range(0.0, 1.0));
    cmd->add_option("--compare", o->compare, "true map (map_server YAML) to measure agreement");
    cmd->add_option("--compare-radius", o->compare_radius_m,
                    "agreement within this distance of the path, metres")
        ->capture_default_str();
    cmd->callback([o, &global] { run_slam(*o, global); });
}

}  // namespace monoscan::cli
