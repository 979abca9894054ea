#include "slam/scan_matcher.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "mapping/log_odds_update.hpp"

namespace monoscan::slam {

namespace {
constexpr double kTableMaxU = 40.0;
constexpr int kTableSize = 4096;
}  // namespace

ScanLikelihood::ScanLikelihood(const ScanMatchConfig& config) : config_(config) {
    config_.validate();
    log_table_.resize(kTableSize + 1);
    table_step_inv_ = kTableSize / kTableMaxU;
    for (int k = 0; k <= kTableSize; ++k)
        log_table_[static_cast<std::size_t>(k)] = static_cast<float>(
            std::log(config_.z_hit * std::exp(-k / table_step_inv_) + config_.z_rand));
}

void ScanLikelihood::set_scan(const RangeScan& scan, const Pose2& T_robot_sensor) {
    scan.validate();
    beams_.clear();
    map_points_.clear();
    const double max_range = std::min(scan.range_max, config_.max_range_m);
    std::vector<std::size_t> returns;
    for (std::size_t i = 0; i < scan.size(); ++i)
        if (scan.is_hit(i) && scan.ranges[i] <= max_range) returns.push_back(i);
    const double s2 = config_.sigma_hit_m * config_.sigma_hit_m;
    std::vector<Eigen::Vector2d> ends;
    for (std::size_t i : returns)
        ends.push_back(T_robot_sensor * mapping::beam_end(scan, i, Pose2(), scan.ranges[i]));
    const double fill_step = config_.resolution_m;  // one point per cell is enough
    for (std::size_t j = 0; j < ends.size(); ++j) {
        map_points_.push_back(ends[j]);
        if (j + 1 == ends.size() || returns[j + 1] != returns[j] + 1) continue;
        const Eigen::Vector2d gap = ends[j + 1] - ends[j];
        const double length = gap.norm();
        if (length >= config_.fill_gap_m || length <= fill_step) continue;
        const int steps = static_cast<int>(length / fill_step);
        for (int k = 1; k <= steps; ++k) map_points_.push_back(ends[j] + gap * (k / (steps + 1.0)));
    }
    // Probabilistic Robotics 6.4 uses a subset of the beams; evenly spread over the returns.
    const std::size_t n = std::min<std::size_t>(returns.size(), config_.beams);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t j = returns.size() == n ? k : k * returns.size() / n;
        const std::size_t i = returns[j];
        const double sigma = mapping::beam_sigma(scan, i, 0.0);
        const Eigen::Vector2d& p = ends[j];
        beams_.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(0.5 / (s2 + sigma * sigma))});
    }
}

double ScanLikelihood::log_likelihood(const DistanceMap& map, const Pose2& T) const {
    const double c = std::cos(T.theta), s = std::sin(T.theta);
    double sum = 0.0;
    for (const Beam& b : beams_) {
        const double x = T.x + c * b.x - s * b.y, y = T.y + s * b.x + c * b.y;
        const float d = map.distance(x, y);
        const double u = static_cast<double>(d * d * b.half_inv_var) * table_step_inv_;
        sum += log_table_[static_cast<std::size_t>(std::min<double>(u, kTableSize))];
    }
    return sum;
}

ScanLikelihood::Match ScanLikelihood::hill_climb(
    const DistanceMap& map, const Pose2& start, double scale,
    const std::function<double(const Pose2&)>& log_prior) const {
    auto objective = [&](const Pose2& p) {
        return scale * log_likelihood(map, p) + (log_prior ? log_prior(p) : 0.0);
    };
    Match m{start, objective(start), 1};
    double step_xy = config_.step_xy_m, step_th = config_.step_theta_rad;
    int refinements = 0;
    // GMapping's ScanMatcher::optimize: the best of the six moves, or halve the steps.
    for (int it = 0; it < config_.max_iterations && refinements <= config_.refinements; ++it) {
        const std::array<Pose2, 6> moves = {Pose2(m.pose.x + step_xy, m.pose.y, m.pose.theta),
                                            Pose2(m.pose.x - step_xy, m.pose.y, m.pose.theta),
                                            Pose2(m.pose.x, m.pose.y + step_xy, m.pose.theta),
                                            Pose2(m.pose.x, m.pose.y - step_xy, m.pose.theta),
                                            Pose2(m.pose.x, m.pose.y, m.pose.theta + step_th),
                                            Pose2(m.pose.x, m.pose.y, m.pose.theta - step_th)};
        double best = m.objective;
        int best_k = -1;
        for (int k = 0; k < 6; ++k) {
            const double v = objective(moves[static_cast<std::size_t>(k)]);
            ++m.evaluations;
            if (v > best) best = v, best_k = k;
        }
        if (best_k < 0) {
            step_xy *= 0.5, step_th *= 0.5;
            ++refinements;
        } else {
            m.pose = moves[static_cast<std::size_t>(best_k)];
            m.objective = best;
        }
    }
    return m;
}

int ScanLikelihood::insert(DistanceMap& map, const Pose2& T) const {
    int inserted = 0;
    for (const Eigen::Vector2d& p : map_points_) {
        const Eigen::Vector2d w = T * p;
        inserted += map.add_point(w.x(), w.y());
    }
    return inserted;
}

}  // namespace monoscan::slam
