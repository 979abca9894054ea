// `monoscan localize`: Monte Carlo localization in a known map (docs/spatial.md)

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"
#include "io/map_picture.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/progress.hpp"
#include "io/scan_sequence.hpp"
#include "io/text.hpp"
#include "localization/mcl.hpp"
#include "localization/odometry_noise.hpp"
#include "localization/tracking_score.hpp"
#include "mapping/scan_cut.hpp"
#include "pipeline/scan_confidence.hpp"

namespace monoscan::cli {

namespace {

struct LocalizeOptions {
    std::filesystem::path map, log, dataset, scans, out, png;
    std::string frames, odom_noise, initial, png_steps = "0,5,10,20";
    int particles = 500;
    int beams = 60;
    bool global = false;
    double fov_deg = 0.0, max_range_m = 0.0;
    double sigma_hit_m = -1.0;
    localization::LocalizationConfig filter;  ///< knobs exposed as options below
    int skip = 20;
    std::uint64_t seed = 1;
    /// Scans under this confidence do not weight the particles (pipeline/scan_confidence.hpp).
    double min_confidence = pipeline::ScanConfidenceConfig{}.min_confidence;
};

std::vector<double> parse_numbers(const std::string& text, const char* option, std::size_t n) {
    std::vector<double> v;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        try {
            std::size_t used = 0;
            v.push_back(std::stod(item, &used));
            if (used != item.size()) throw std::invalid_argument(item);
            if (!std::isfinite(v.back()) || std::abs(v.back()) > io::kMaxCoordinateM)
                throw UsageError(std::string(option) + ": '" + item +
                                 "' is not finite or beyond the limit of +-" +
                                 io::format_number(io::kMaxCoordinateM));
        } catch (const UsageError&) {
            throw;
        } catch (const std::exception&) {
            throw UsageError(std::string(option) + ": '" + item + "' is not a number");
        }
    }
    if (n && v.size() != n)
        throw UsageError(std::string(option) + ": expected " + std::to_string(n) +
                         " comma-separated numbers");
    return v;
}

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

    localization::LocalizationConfig config = o.filter;
    config.particles = o.particles;
    config.beams = o.beams;
    config.seed = o.seed;
    if (o.sigma_hit_m > 0) config.sigma_hit_m = o.sigma_hit_m;
    try {
        config.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }

    // Odometry: the sequence's own, or synthesized from the reference poses with noise.
    std::vector<Pose2> odometry;
    bool have_reference = true;
    for (int i = first; i < last; ++i)
        have_reference = have_reference && seq.scans[static_cast<std::size_t>(i)].reference;
    if (!o.odom_noise.empty()) {
        const std::vector<double> noise = parse_numbers(o.odom_noise, "--odom-noise", 2);
        if (!have_reference)
            throw Error(seq.source, 0, "--odom-noise needs reference poses for every scan");
        std::vector<Pose2> reference;
        for (int i = first; i < last; ++i)
            reference.push_back(*seq.scans[static_cast<std::size_t>(i)].reference);
        odometry = localization::noisy_odometry(
            reference, {noise[0], noise[1] * std::numbers::pi / 180.0}, o.seed);
    } else {
        for (int i = first; i < last; ++i) {
            const auto& s = seq.scans[static_cast<std::size_t>(i)];
            if (!s.odometry)
                throw Error(seq.source, 0,
                            "scan " + std::to_string(s.index) +
                                " has no odometry (use --odom-noise to make it "
                                "from the reference poses)");
            odometry.push_back(*s.odometry);
        }
    }

    const localization::LikelihoodField field(map.grid, map.config, config.max_distance_m);
    localization::MonteCarloLocalizer mcl(config, field);
    if (o.global) {
        mcl.initialize_global();
    } else if (!o.initial.empty()) {
        const auto v = parse_numbers(o.initial, "--initial", 3);
        mcl.initialize_pose(Pose2(v[0], v[1], v[2] * std::numbers::pi / 180.0));
    } else {
        const auto& s0 = seq.scans[static_cast<std::size_t>(first)];
        if (!s0.reference)
            throw UsageError("the first scan has no reference pose: give --initial or --global");
        mcl.initialize_pose(*s0.reference);
    }

    std::set<int> png_steps;
    if (!o.png.empty())
        for (double v : parse_numbers(o.png_steps, "--png-steps", 0)) png_steps.insert(int(v));
    // The known part of the map (plus 1 m), with the estimated track so far (start marked).
    const io::MapPicture base = io::map_picture(map.grid, 1.0);
    std::vector<Eigen::Vector2d> track;
    auto draw_step = [&](int step, const std::optional<Pose2>& truth, const Pose2& estimate) {
        std::vector<Pose2> poses;
        std::vector<double> weights;
        for (const auto& p : mcl.particles()) {
            poses.push_back(p.pose);
            weights.push_back(p.weight);
        }
        std::filesystem::path file = o.png;
        file += "_step" + std::to_string(step) + ".png";
        io::write_image_atomic(
            file, io::particle_step_picture(base, track, poses, weights, truth, estimate));
    };

    std::ostringstream csv;
    csv << "index,stamp,x,y,theta\n" << std::setprecision(10);
    localization::TrackingScore score({.skip = o.skip});
    int jumps = 0, no_beams = 0, no_returns = 0, unconfident = 0;
    bool converged = false;
    io::Progress progress("localize", static_cast<std::size_t>(last - first), global.quiet);
    for (int i = first; i < last; ++i) {
        progress.tick();
        const int step = i - first;
        const io::PosedScan& s = seq.scans[static_cast<std::size_t>(i)];
        RangeScan scan;
        try {
            scan = mapping::cut_scan(s.scan, cut);
        } catch (const std::invalid_argument& e) {
            throw Error(seq.source, s.line,
                        "scan " + std::to_string(s.index) + ": " + cut_scan_message(e.what()));
        }
        // A degraded frame (pipeline/scan_confidence.hpp) is not trusted: the filter moves
        // with the odometry and is not weighted by it (every beam invalid).
        const bool skip = s.confidence && *s.confidence < o.min_confidence;
        if (skip) std::fill(scan.ranges.begin(), scan.ranges.end(), NAN);
        unconfident += skip;
        if (step == 0 && png_steps.count(-1)) draw_step(-1, s.reference, mcl.estimate());
        const localization::UpdateResult r =
            mcl.update(odometry[static_cast<std::size_t>(step)], scan);
        bool any_return = false;
        for (std::size_t b = 0; b < scan.size() && !any_return; ++b) any_return = scan.is_hit(b);
        jumps += r.status == localization::UpdateStatus::kOdometryJump;
        no_beams += r.status == localization::UpdateStatus::kNoBeams && !skip;
        no_returns += !any_return && r.status != localization::UpdateStatus::kNoBeams;
        converged = r.converged;
        csv << s.index << ',' << scan.stamp << ',' << r.estimate.x << ',' << r.estimate.y << ','
            << r.estimate.theta << '\n';
        if (s.reference) score.add(step, r.estimate, *s.reference, r.converged);
        track.emplace_back(r.estimate.x, r.estimate.y);
        if (png_steps.count(step)) draw_step(step, s.reference, r.estimate);
    }
    progress.finish();
    io::write_file_atomic(o.out, csv.str());
    std::cout << "localize: " << (last - first) << " scans, " << config.particles << " particles, "
              << (o.global ? "global" : "tracking") << " start; wrote " << o.out.string() << '\n';
    if (jumps) std::cout << "warning: " << jumps << " odometry jumps skipped\n";
    if (no_beams) std::cout << "warning: " << no_beams << " scans without usable beams\n";
    std::cout << "skipped " << unconfident << " scans under confidence " << o.min_confidence
              << " (odometry only)\n";
    if (no_returns)
        std::cout << "note: " << no_returns
                  << " scans without any return within range (free rays only)\n";
    const localization::TrackingScoreResult t = score.result();
    if (t.counted > 0)
        std::cout << "error after the first " << o.skip << " scans: mean position "
                  << t.mean_position_m << " m, mean |heading| "
                  << t.mean_heading_rad * 180.0 / std::numbers::pi << " deg over " << t.counted
                  << " scans\n";
    if (have_reference)
        std::cout << "converged (spread < " << config.converged_spread_m
                  << " m and error < 0.2 m) at scan "
                  << (t.converged_at < 0 ? std::string("never") : std::to_string(t.converged_at))
                  << '\n';
    std::cout << "status: " << (converged ? "converged" : "lost (particles spread out)") << '\n';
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
    cmd->add_option("--skip", o->skip, "scans left out of the error metric at the start")
        ->capture_default_str()
        ->check(in_range(0, 1000000000));
    cmd->add_option("--png", o->png, "prefix for particle cloud pictures (<prefix>_step<k>.png)");
    cmd->add_option("--png-steps", o->png_steps, "steps to draw (-1 = before the first update)")
        ->capture_default_str();
    cmd->callback([o, &global] { run_localize(*o, global); });
}

}  // namespace monoscan::cli
