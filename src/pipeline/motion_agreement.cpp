#include "pipeline/motion_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/statistics.hpp"

namespace monoscan::pipeline {

namespace {

// The median disagreement of scan a's hits seen from scan b, or nothing with too few beams.
std::optional<double> pair_disagreement(const RangeScan& a, const RangeScan& b, const Pose2& T_b_a,
                                        int min_beams) {
    std::vector<double> errors;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!a.is_hit(i)) continue;
        const double r = a.ranges[i], angle = a.angle(i);
        const Eigen::Vector2d p = T_b_a * Eigen::Vector2d(r * std::cos(angle), r * std::sin(angle));
        const double d = p.norm();
        if (d <= 0.0) continue;
        // The bearing from beam 0 in the scan's direction of increase (360-degree scans too).
        double from_first = normalize_angle(std::atan2(p.y(), p.x()) - b.angle_min);
        if (b.angle_increment > 0.0 && from_first < 0.0) from_first += 2.0 * std::numbers::pi;
        if (b.angle_increment < 0.0 && from_first > 0.0) from_first -= 2.0 * std::numbers::pi;
        const double k = std::round(from_first / b.angle_increment);
        if (!(k >= 0.0 && k < static_cast<double>(b.size()))) continue;
        const auto beam = static_cast<std::size_t>(k);
        if (b.is_hit(beam)) errors.push_back(std::abs(b.ranges[beam] - d) / d);
    }
    if (errors.size() < static_cast<std::size_t>(min_beams)) return std::nullopt;
    return median(std::move(errors));
}

}  // namespace

void MotionAgreementConfig::validate() const {
    if (!(min_move_m > 0.0 && std::isfinite(min_move_m)))
        throw std::invalid_argument("MotionAgreementConfig: min_move_m must be > 0 metres");
    if (min_beams < 1) throw std::invalid_argument("MotionAgreementConfig: min_beams must be >= 1");
    if (min_pairs < 1) throw std::invalid_argument("MotionAgreementConfig: min_pairs must be >= 1");
    if (!(max_disagreement >= 0.0))
        throw std::invalid_argument("MotionAgreementConfig: max_disagreement must be >= 0");
}

MotionAgreement motion_agreement(std::span<const RangeScan> scans, std::span<const Pose2> poses,
                                 const MotionAgreementConfig& config) {
    config.validate();
    if (scans.size() != poses.size())
        throw std::invalid_argument("motion_agreement: one pose per scan");
    std::vector<double> per_pair;
    // The search for scan i's partner starts where scan i-1's ended, so a run that stands still
    // for long costs one pass, not one per scan.
    std::size_t j = 1;
    for (std::size_t i = 0; i + 1 < scans.size(); ++i) {
        for (j = std::max(j, i + 1); j < scans.size(); ++j) {
            const Pose2 T_j_i = poses[j].between(poses[i]);
            if (std::hypot(T_j_i.x, T_j_i.y) < config.min_move_m) continue;
            if (const auto e = pair_disagreement(scans[i], scans[j], T_j_i, config.min_beams))
                per_pair.push_back(*e);
            break;  // the first scan far enough away only: pairs stay about min_move_m apart
        }
    }
    MotionAgreement out;
    out.pairs = static_cast<int>(per_pair.size());
    if (!per_pair.empty()) out.disagreement = median(std::move(per_pair));
    return out;
}

}  // namespace monoscan::pipeline
