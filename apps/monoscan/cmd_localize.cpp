// `monoscan localize`: Monte Carlo localization in a known map (docs/spatial.md)

#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "commands.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/scan_sequence.hpp"
#include "io/trajectory_csv.hpp"
#include "localization/mcl.hpp"
#include "localize_jobs.hpp"
#include "mapping/scan_cut.hpp"
#include "motion_check.hpp"
#include "pipeline/scan_confidence.hpp"

namespace monoscan::cli {

namespace {

struct LocalizeOptions {
    std::filesystem::path map, log, dataset, scans, out, png;
    std::string frames, odom_noise, initial, png_steps = "0,5,10,20";
    int particles = 500, beams = 60;
    bool global = false, no_motion_check = false;
    double fov_deg = 0.0, max_range_m = 0.0;
    double sigma_hit_m = -1.0;
    localization::LocalizationConfig filter;  ///< knobs exposed as options below
    int skip = 20;
    std::uint64_t seed = 1;
    /// Scans under this confidence do not weight the particles (pipeline/scan_confidence.hpp).
    double min_confidence = pipeline::ScanConfidenceConfig{}.min_confidence;
};

void run_localize(const LocalizeOptions& o, const GlobalOptions& global) {
    if (o.log.empty() == o.dataset.empty())
        throw UsageError("give either --log or --dataset (with --scans)");
    if (!o.dataset.empty() && o.scans.empty()) throw UsageError("--dataset needs --scans");
    if (o.global && !o.initial.empty())
        throw UsageError("--global and --initial exclude each other");

    const io::LoadedMap map = io::read_occupancy_map(o.map);
    io::ScanSequence seq = o.log.empty() ? io::read_dataset_sequence(o.dataset, o.scans)
                                         : io::read_carmen_sequence(o.log, 0.0);
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(seq.scans.size()));
    const mapping::ScanCut cut{o.fov_deg * std::numbers::pi / 180.0, o.max_range_m};

    const localization::LocalizationConfig config =
        localize_config(o.filter, o.particles, o.beams, o.seed, o.sigma_hit_m);
    // Odometry: the sequence's own, or synthesized from the reference poses with noise.
    const std::vector<Pose2> odometry = localize_odometry(seq, first, last, o.odom_noise, o.seed);
    if (!o.dataset.empty() && !o.no_motion_check)  // camera scans (a laser's follow the motion)
        require_scans_follow_motion(seq.source, std::span(seq.scans).subspan(first, last - first),
                                    odometry, o.min_confidence, "odom");
    const localization::LikelihoodField field(map.grid, map.config, config.max_distance_m);
    localization::MonteCarloLocalizer mcl(config, field);
    start_filter(mcl, o.global, o.initial, seq, first);
    const StepPictures pictures(o.png, o.png_steps, map.grid);

    const LocalizeRun run = run_filter(mcl, seq, first, last, odometry, cut, o.skip,
                                       o.min_confidence, pictures, global.quiet);
    io::write_file_atomic(o.out, io::trajectory_csv_text(run.trajectory, 10));
    std::cout << "localize: " << (last - first) << " scans, " << config.particles << " particles, "
              << (o.global ? "global" : "tracking") << " start; wrote " << o.out.string() << '\n';
    print_localize_summary(std::cout, run, o.skip, o.min_confidence,
                           has_reference_poses(seq, first, last), config.converged_spread_m);
}

}  // namespace

void register_localize(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand("localize", "Monte Carlo localization in a known map");
    auto o = std::make_shared<LocalizeOptions>();
    cmd->add_option("--map", o->map, "map_server YAML of the map")->required();
    cmd->add_option("--log", o->log, "CARMEN log (plain or .gz)");
    cmd->add_option("--dataset", o->dataset, "dataset folder (odometry and truth in frames.csv)");
    cmd->add_option("--scans", o->scans, "folder with scans.jsonl made by `monoscan scan`");
    cmd->add_option("--out", o->out, "trajectory CSV (index,stamp,x,y,theta)")
        ->required()
        ->check(non_empty_path());
    cmd->add_option("--particles", o->particles, "particle count")
        ->capture_default_str()
        ->check(in_range(1, localization::LocalizationConfig::kMaxParticles));
    cmd->add_option("--beams", o->beams, "beams used per scan")
        ->capture_default_str()
        ->check(in_range(1, 100000));
    cmd->add_flag("--global", o->global, "global localization (particles over all free space)");
    cmd->add_option("--initial", o->initial,
                    "x,y,theta_deg start for tracking (default: the first reference pose)");
    cmd->add_option("--odom-noise", o->odom_noise,
                    "fraction,deg_per_m: make odometry from the reference poses with this noise "
                    "(e.g. 0.05,2)");
    cmd->add_option("--seed", o->seed, "random seed (filter and odometry noise)")
        ->capture_default_str();
    cmd->add_option("--frames", o->frames, "scans A:B only (0-based, like a Python slice)");
    cmd->add_option("--fov-deg", o->fov_deg, "keep only the central field of view, degrees")
        ->check(in_range(0.0, 360.0));
    cmd->add_option("--max-range", o->max_range_m, "shorten the range limit, metres")
        ->check(in_range(0.0, 1000.0));
    cmd->add_option("--sigma-hit", o->sigma_hit_m,
                    "likelihood field end point sigma, metres (<= 0: automatic)")
        ->check(in_range(-1.0, 100.0));
    cmd->add_option("--min-neff-ratio", o->filter.min_neff_ratio,
                    "adaptive tempering: keep this fraction of the effective sample size per "
                    "update (0 = off)")
        ->capture_default_str()
        ->check(in_range(0.0, 1.0));
    cmd->add_option("--max-free-rays", o->filter.max_free_rays,
                    "use at most this many no-return beams per scan, evenly spread (0 = all); "
                    "faster, less robust")
        ->capture_default_str()
        ->check(in_range(0, 100000));
    cmd->add_option("--global-oversampling", o->filter.global_oversampling,
                    "global start: draw this many times --particles poses, keep the likeliest "
                    "--particles after the first scan")
        ->capture_default_str()
        ->check(in_range(1, 10000));
    cmd->add_option("--non-free-weight", o->filter.non_free_pose_weight,
                    "weight factor per scan of a particle outside the map's free cells (1 = off)")
        ->capture_default_str()
        ->check(in_range(0.0, 1.0));
    cmd->add_option("--spread-sigma-gain", o->filter.spread_sigma_gain,
                    "sensor sigma grows by this times the particle spread (0 = off)")
        ->capture_default_str()
        ->check(in_range(0.0, 100.0));
    cmd->add_option("--free-ray-max", o->filter.free_ray_max_m,
                    "use no-return beams as free rays up to this many metres (0 = off)")
        ->capture_default_str()
        ->check(in_range(0.0, 1000.0));
    cmd->add_option("--min-confidence", o->min_confidence,
                    "scans whose confidence (scans.jsonl, CARMEN comment) is under this move the "
                    "particles by odometry only; 0 = use all")
        ->capture_default_str()
        ->check(in_range(0.0, 1.0));
    add_motion_check_flag(*cmd, o->no_motion_check);
    cmd->add_option("--skip", o->skip, "scans left out of the error metric at the start")
        ->capture_default_str()
        ->check(in_range(0, 1000000000));
    cmd->add_option("--png", o->png, "prefix for particle cloud pictures (<prefix>_step<k>.png)");
    cmd->add_option("--png-steps", o->png_steps, "steps to draw (-1 = before the first update)")
        ->capture_default_str();
    cmd->callback([o, &global] { run_localize(*o, global); });
}

}  // namespace monoscan::cli
