#include "motion_check.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/error.hpp"
#include "io/text.hpp"
#include "pipeline/motion_agreement.hpp"

namespace monoscan::cli {

void add_motion_check_flag(CLI::App& cmd, bool& skip) {
    cmd.add_flag("--no-motion-check", skip,
                 "use camera scans even when they do not follow the poses' motion (the check "
                 "catches a wrong camera pitch; docs/robustness.md)");
}

namespace {

void require_agreement(const std::string& source, const std::vector<RangeScan>& scans,
                       const std::vector<Pose2>& poses, const std::string& pose_name) {
    const pipeline::MotionAgreementConfig config;
    const pipeline::MotionAgreement m = pipeline::motion_agreement(scans, poses, config);
    if (!m.disagrees(config)) return;
    const auto percent = [](double v) { return std::to_string(std::lround(100.0 * v)) + " %"; };
    throw Error(source, 0,
                "the scans do not follow the " + pose_name + " poses' motion: scans " +
                    io::format_number(config.min_move_m) + " m apart disagree by " +
                    percent(m.disagreement) + " (median of " + std::to_string(m.pairs) +
                    " pairs; at most " + percent(config.max_disagreement) +
                    "), as with a wrong camera pitch in the dataset; --no-motion-check uses "
                    "them anyway");
}

bool trusted(const io::PosedScan& s, double min_confidence) {
    return !s.confidence || *s.confidence >= min_confidence;
}

}  // namespace

void require_scans_follow_motion(const std::string& source, std::span<const io::PosedScan> scans,
                                 std::span<const Pose2> poses, double min_confidence,
                                 const std::string& pose_name) {
    if (scans.size() != poses.size())
        throw std::logic_error("require_scans_follow_motion: one pose per scan");
    std::vector<RangeScan> measured;
    std::vector<Pose2> at;
    for (std::size_t i = 0; i < scans.size(); ++i) {
        if (!trusted(scans[i], min_confidence)) continue;
        measured.push_back(scans[i].scan);
        at.push_back(poses[i]);
    }
    require_agreement(source, measured, at, pose_name);
}

void require_scans_follow_motion(const io::ScanSequence& seq, int first, int last, bool gt,
                                 double min_confidence) {
    std::vector<RangeScan> measured;
    std::vector<Pose2> at;
    for (int i = first; i < last; ++i) {
        const io::PosedScan& s = seq.scans[static_cast<std::size_t>(i)];
        const std::optional<Pose2>& pose = gt ? s.reference : s.odometry;
        if (!pose || !trusted(s, min_confidence)) continue;
        measured.push_back(s.scan);
        at.push_back(*pose);
    }
    require_agreement(seq.source, measured, at, gt ? "gt" : "odom");
}

}  // namespace monoscan::cli
