#include "slam_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/carmen.hpp"
#include "io/dataset.hpp"
#include "localization/odometry_noise.hpp"
#include "motion_check.hpp"
#include "slam/odometry_source.hpp"

namespace monoscan::cli {

namespace {

// The log's front-laser scans, with the odometry the log carries (reset when it never moves).
io::ScanSequence read_log(const std::filesystem::path& path, SlamInput& input) {
    const io::CarmenLog log = io::read_carmen(path);
    io::ScanSequence seq{path.string(), {}};
    std::vector<double> stamps, odom_stamps;
    std::vector<Pose2> odom_poses, from_lasers;
    for (const io::CarmenLaser& l : log.lasers) {
        if (l.kind == io::CarmenLaser::Kind::kRear) continue;
        seq.scans.push_back({static_cast<int>(seq.scans.size()), l.scan, l.laser_pose, l.robot_pose,
                             l.line, l.confidence});
        stamps.push_back(l.scan.stamp);
        from_lasers.push_back(l.robot_pose);
    }
    if (seq.scans.empty()) throw Error(seq.source, 0, "no front laser scans in the log");
    for (const io::CarmenOdom& o : log.odometry)
        odom_stamps.push_back(o.timestamp), odom_poses.push_back(o.pose);
    if (!odom_poses.empty() && slam::poses_move(odom_poses) &&
        std::is_sorted(odom_stamps.begin(), odom_stamps.end())) {
        const auto odom = slam::interpolate_poses(odom_stamps, odom_poses, stamps);
        for (std::size_t i = 0; i < odom.size(); ++i) seq.scans[i].odometry = odom[i];
        input.odometry_from = "ODOM lines";
    } else if (slam::poses_move(from_lasers)) {
        input.odometry_from = "the laser lines' odometry fields";
    } else {
        for (auto& s : seq.scans) s.odometry.reset();
    }
    // Old-style lines carry no geometry: io::read_carmen takes it from PARAM lines, else
    // CARMEN's 180-degree front laser.
    input.laser_geometry_assumed = log.lasers.front().kind == io::CarmenLaser::Kind::kFront &&
                                   !log.params.count("laser_front_laser_fov") &&
                                   !log.params.count("laser_front_laser_resolution");
    return seq;
}

std::vector<double> parse_noise(const std::string& text) {
    std::vector<double> v;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) {
        char* end = nullptr;
        v.push_back(std::strtod(item.c_str(), &end));
        if (item.empty() || *end != '\0' || !(std::isfinite(v.back()) && v.back() >= 0))
            throw UsageError("--odom-noise: '" + item + "' is not a number >= 0");
    }
    if (v.size() != 4) throw UsageError("--odom-noise: expected a1,a2_deg_per_m,a3,a4");
    return v;
}

}  // namespace

SlamInput read_slam_input(const SlamInputOptions& o) {
    if (o.log.empty() == o.dataset.empty())
        throw UsageError("give either --log or --dataset (with --scans)");
    if (!o.dataset.empty() && o.scans.empty()) throw UsageError("--dataset needs --scans");
    SlamInput input;
    input.odometry_from = "the frame table";
    io::ScanSequence seq =
        o.log.empty() ? io::read_dataset_sequence(o.dataset, o.scans) : read_log(o.log, input);
    input.source = seq.source;
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(seq.scans.size()));
    input.scans.assign(seq.scans.begin() + first, seq.scans.begin() + last);
    if (input.scans.empty()) throw Error(input.source, 0, "--frames selects no scan");
    // A degraded frame is not trusted (docs/robustness.md, "Per-scan confidence"), as in map and
    // localize: every beam NaN, so the filter moves by odometry only and no map inserts it.
    input.withheld.assign(input.scans.size(), false);
    for (std::size_t i = 0; i < input.scans.size(); ++i) {
        io::PosedScan& s = input.scans[i];
        input.with_confidence += s.confidence.has_value();
        if (!s.confidence || *s.confidence >= o.min_confidence) continue;
        std::fill(s.scan.ranges.begin(), s.scan.ranges.end(), NAN);
        input.withheld[i] = true;
        ++input.unconfident;
    }
    for (const auto& s : input.scans)
        if (s.reference) input.reference.push_back(*s.reference);
    if (input.reference.size() != input.scans.size()) input.reference.clear();
    if (!o.odom_noise.empty()) {  // the benchmark's odometry: the reference poses, corrupted
        const std::vector<double> v = parse_noise(o.odom_noise);
        if (input.reference.empty())
            throw Error(input.source, 0, "--odom-noise needs a reference pose for every scan");
        input.odometry = localization::noisy_odometry_rtr(
            input.reference,
            localization::RtrOdometryNoise{v[0], v[1] * std::numbers::pi / 180.0, v[2], v[3]},
            o.noise_seed);
        input.odometry_from = "the reference poses with --odom-noise";
    } else {
        for (const auto& s : input.scans) {
            if (!s.odometry)
                throw Error(input.source, 0,
                            "the log has no odometry (no ODOM line or laser odometry field "
                            "moves); --odom-noise makes it from the reference poses");
            input.odometry.push_back(*s.odometry);
        }
    }
    if (!o.dataset.empty() && !o.no_motion_check)  // camera scans (a laser's follow the motion)
        require_scans_follow_motion(input.source, input.scans, input.odometry, o.min_confidence,
                                    "odom");
    for (std::size_t i = 0; i < input.odometry.size(); ++i) {
        const Pose2& p = input.odometry[i];
        if (!(std::abs(p.x) <= o.max_extent_m && std::abs(p.y) <= o.max_extent_m &&
              std::isfinite(p.theta)))
            throw Error(input.source, 0,
                        "scan " + std::to_string(input.scans[i].index) +
                            ": odometry pose is not finite or beyond " +
                            std::to_string(static_cast<int>(o.max_extent_m)) + " m");
    }
    return input;
}

}  // namespace monoscan::cli
