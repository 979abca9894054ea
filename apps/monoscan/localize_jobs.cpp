#include "localize_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/range_scan.hpp"
#include "io/atomic_file.hpp"
#include "io/progress.hpp"
#include "io/text.hpp"
#include "localization/odometry_noise.hpp"

namespace monoscan::cli {

std::vector<double> parse_option_numbers(const std::string& text, const char* option,
                                         std::size_t n) {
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

localization::LocalizationConfig localize_config(localization::LocalizationConfig config,
                                                 int particles, int beams, std::uint64_t seed,
                                                 double sigma_hit_m) {
    config.particles = particles;
    config.beams = beams;
    config.seed = seed;
    if (sigma_hit_m > 0) config.sigma_hit_m = sigma_hit_m;
    try {
        config.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    return config;
}

bool has_reference_poses(const io::ScanSequence& seq, int first, int last) {
    bool have_reference = true;
    for (int i = first; i < last; ++i)
        have_reference = have_reference && seq.scans[static_cast<std::size_t>(i)].reference;
    return have_reference;
}

std::vector<Pose2> localize_odometry(const io::ScanSequence& seq, int first, int last,
                                     const std::string& noise_text, std::uint64_t seed) {
    std::vector<Pose2> odometry;
    if (!noise_text.empty()) {
        const std::vector<double> noise = parse_option_numbers(noise_text, "--odom-noise", 2);
        if (!has_reference_poses(seq, first, last))
            throw Error(seq.source, 0, "--odom-noise needs reference poses for every scan");
        std::vector<Pose2> reference;
        for (int i = first; i < last; ++i)
            reference.push_back(*seq.scans[static_cast<std::size_t>(i)].reference);
        return localization::noisy_odometry(reference,
                                            {noise[0], noise[1] * std::numbers::pi / 180.0}, seed);
    }
    for (int i = first; i < last; ++i) {
        const auto& s = seq.scans[static_cast<std::size_t>(i)];
        if (!s.odometry)
            throw Error(seq.source, 0,
                        "scan " + std::to_string(s.index) +
                            " has no odometry (use --odom-noise to make it "
                            "from the reference poses)");
        odometry.push_back(*s.odometry);
    }
    return odometry;
}

void start_filter(localization::MonteCarloLocalizer& mcl, bool global, const std::string& initial,
                  const io::ScanSequence& seq, int first) {
    if (global) {
        mcl.initialize_global();
    } else if (!initial.empty()) {
        const auto v = parse_option_numbers(initial, "--initial", 3);
        mcl.initialize_pose(Pose2(v[0], v[1], v[2] * std::numbers::pi / 180.0));
    } else {
        const auto& s0 = seq.scans[static_cast<std::size_t>(first)];
        if (!s0.reference)
            throw UsageError("the first scan has no reference pose: give --initial or --global");
        mcl.initialize_pose(*s0.reference);
    }
}

StepPictures::StepPictures(const std::filesystem::path& prefix, const std::string& steps,
                           const mapping::OccupancyGrid& grid)
    : prefix_(prefix) {
    if (prefix.empty()) return;
    for (double v : parse_option_numbers(steps, "--png-steps", 0)) steps_.insert(int(v));
    base_ = io::map_picture(grid, 1.0);
}

void StepPictures::draw(int step, const localization::MonteCarloLocalizer& mcl,
                        const std::vector<Eigen::Vector2d>& track,
                        const std::optional<Pose2>& truth, const Pose2& estimate) const {
    std::vector<Pose2> poses;
    std::vector<double> weights;
    for (const auto& p : mcl.particles()) {
        poses.push_back(p.pose);
        weights.push_back(p.weight);
    }
    std::filesystem::path file = prefix_;
    file += "_step" + std::to_string(step) + ".png";
    io::write_image_atomic(
        file, io::particle_step_picture(base_, track, poses, weights, truth, estimate));
}

LocalizeRun run_filter(localization::MonteCarloLocalizer& mcl, const io::ScanSequence& seq,
                       int first, int last, const std::vector<Pose2>& odometry,
                       const mapping::ScanCut& cut, int skip, double min_confidence,
                       const StepPictures& pictures, bool quiet) {
    LocalizeRun run;
    localization::TrackingScore score({.skip = skip});
    std::vector<Eigen::Vector2d> track;
    io::Progress progress("localize", static_cast<std::size_t>(last - first), quiet);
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
        const bool unconfident = s.confidence && *s.confidence < min_confidence;
        if (unconfident) std::fill(scan.ranges.begin(), scan.ranges.end(), NAN);
        run.unconfident += unconfident;
        run.with_confidence += s.confidence.has_value();
        if (step == 0 && pictures.wanted(-1))
            pictures.draw(-1, mcl, track, s.reference, mcl.estimate());
        const localization::UpdateResult r =
            mcl.update(odometry[static_cast<std::size_t>(step)], scan);
        bool any_return = false;
        for (std::size_t b = 0; b < scan.size() && !any_return; ++b) any_return = scan.is_hit(b);
        run.jumps += r.status == localization::UpdateStatus::kOdometryJump;
        run.no_beams += r.status == localization::UpdateStatus::kNoBeams && !unconfident;
        run.no_returns += !any_return && r.status != localization::UpdateStatus::kNoBeams;
        run.converged = r.converged;
        run.trajectory.push_back({s.index, scan.stamp, r.estimate});
        if (s.reference) score.add(step, r.estimate, *s.reference, r.converged);
        track.emplace_back(r.estimate.x, r.estimate.y);
        if (pictures.wanted(step)) pictures.draw(step, mcl, track, s.reference, r.estimate);
    }
    progress.finish();
    run.score = score.result();
    return run;
}

void print_localize_summary(std::ostream& out, const LocalizeRun& run, int skip,
                            double min_confidence, bool have_reference, double converged_spread_m) {
    if (run.jumps) out << "warning: " << run.jumps << " odometry jumps skipped\n";
    if (run.no_beams) out << "warning: " << run.no_beams << " scans without usable beams\n";
    if (run.with_confidence > 0)  // a laser log's scans carry no confidence: nothing to say
        out << "skipped " << run.unconfident << " scans under confidence " << min_confidence
            << " (odometry only)\n";
    if (run.no_returns)
        out << "note: " << run.no_returns
            << " scans without any return within range (free rays only)\n";
    const localization::TrackingScoreResult& t = run.score;
    if (t.counted > 0)
        out << "error after the first " << skip << " scans: mean position " << t.mean_position_m
            << " m, mean |heading| " << t.mean_heading_rad * 180.0 / std::numbers::pi
            << " deg over " << t.counted << " scans\n";
    if (have_reference)
        out << "converged (spread < " << converged_spread_m << " m and error < 0.2 m) at scan "
            << (t.converged_at < 0 ? std::string("never") : std::to_string(t.converged_at)) << '\n';
    out << "status: " << (run.converged ? "converged" : "lost (particles spread out)") << '\n';
}

}  // namespace monoscan::cli
