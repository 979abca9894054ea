#include "slam/wall_run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace monoscan::slam {

namespace {
double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    return (a + t * ab - p).norm();
}
// Direction modulo pi, relative to `reference`, in [-pi/2, pi/2).
double direction_offset(double angle, double reference) {
    double d = std::fmod(angle - reference, std::numbers::pi);
    if (d < -std::numbers::pi / 2) d += std::numbers::pi;
    if (d >= std::numbers::pi / 2) d -= std::numbers::pi;
    return d;
}
}  // namespace

std::vector<Pose2> anchor_trajectory(const std::vector<Pose2>& estimate,
                                     const Pose2& reference_first) {
    std::vector<Pose2> out;
    if (estimate.empty()) return out;
    const Pose2 T = reference_first * estimate.front().inverse();
    out.reserve(estimate.size());
    for (const Pose2& p : estimate) out.push_back(T * p);
    return out;
}

TrajectoryError trajectory_error(const std::vector<Pose2>& estimate,
                                 const std::vector<Pose2>& reference) {
    if (estimate.size() != reference.size())
        throw std::invalid_argument("trajectory_error: the trajectories differ in length");
    TrajectoryError e;
    e.poses = static_cast<int>(estimate.size());
    if (estimate.empty()) return e;
    double sq = 0.0, heading = 0.0;
    for (std::size_t k = 0; k < estimate.size(); ++k) {
        const double d = std::hypot(estimate[k].x - reference[k].x, estimate[k].y - reference[k].y);
        sq += d * d;
        const double h = std::abs(normalize_angle(estimate[k].theta - reference[k].theta)) * 180.0 /
                         std::numbers::pi;
        heading += h;
        e.heading_max_deg = std::max(e.heading_max_deg, h);
        e.final_position_m = d;
    }
    e.ate_rmse_m = std::sqrt(sq / static_cast<double>(estimate.size()));
    e.heading_mean_deg = heading / static_cast<double>(estimate.size());
    return e;
}

std::optional<double> mapped_wall_direction(
    const std::vector<Pose2>& poses, const std::vector<std::vector<segment::WallSegment>>& segments,
    const Eigen::Vector2d& a, const Eigen::Vector2d& b, double max_distance_m) {
    const double truth = std::atan2(b.y() - a.y(), b.x() - a.x());
    const double window = 20.0 * std::numbers::pi / 180.0;
    double sum = 0.0, weight = 0.0;
    for (std::size_t k = 0; k < std::min(poses.size(), segments.size()); ++k)
        for (const auto& s : segments[k]) {
            const Eigen::Vector2d wa = poses[k] * s.a, wb = poses[k] * s.b;
            if (distance_to_segment(wa, a, b) > max_distance_m ||
                distance_to_segment(wb, a, b) > max_distance_m)
                continue;
            const double d = direction_offset(poses[k].theta + s.angle(), truth);
            if (std::abs(d) > window) continue;
            sum += d * s.length();
            weight += s.length();
        }
    if (weight <= 0) return std::nullopt;
    return direction_offset(truth + sum / weight, 0.0);
}

}  // namespace monoscan::slam
