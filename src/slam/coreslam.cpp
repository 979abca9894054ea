#include "slam/coreslam.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "localization/motion_model.hpp"
#include "mapping/log_odds_update.hpp"
#include "mapping/ray_casting.hpp"

namespace monoscan::slam {

namespace {
constexpr std::uint16_t kNoObstacle = 65535;
constexpr std::uint16_t kUnknown = 32768;  // tinySLAM's initial (OBSTACLE + NO_OBSTACLE) / 2
}  // namespace

CoreSlam::CoreSlam(const CoreSlamConfig& config)
    : config_(config),
      map_(mapping::GridGeometry(config.resolution_m, Eigen::Vector2d::Zero(), 0, 0), kUnknown),
      rng_(config.seed) {
    config_.validate();
}

double CoreSlam::score(const Pose2& pose) const {
    const mapping::GridGeometry& g = map_.geometry();
    double sum = 0.0;
    for (const Eigen::Vector2d& p : scored_) sum += map_.value_or_fill(g.cell_of(pose * p));
    return scored_.empty() ? 0.0 : sum / static_cast<double>(scored_.size());
}

void CoreSlam::integrate(const Pose2& pose) {
    const double half = config_.hole_width_m / 2;
    const Eigen::Vector2d origin = pose * sensor_;
    Eigen::Vector2d lo = origin, hi = origin;
    for (const Eigen::Vector2d& p : points_) {
        const Eigen::Vector2d w = pose * p;
        const Eigen::Vector2d dir = (w - origin).normalized();
        lo = lo.cwiseMin(w + dir * half), hi = hi.cwiseMax(w + dir * half);
    }
    map_.grow_to_include(lo - Eigen::Vector2d::Constant(half), hi + Eigen::Vector2d::Constant(half),
                         64);
    const int q = config_.quality;
    for (const Eigen::Vector2d& p : points_) {
        const Eigen::Vector2d w = pose * p;
        const double range = (w - origin).norm();
        if (range < 1e-6) continue;
        const Eigen::Vector2d end = origin + (w - origin) * ((range + half) / range);
        // tinySLAM II ts_map_laser_ray: free, then the V-shaped hole around the end point.
        mapping::traverse_segment(
            map_.geometry(), origin, end, [&](mapping::CellIndex c, double a, double b) {
                if (!map_.geometry().contains(c)) return;
                const double s = std::abs(0.5 * (a + b) - range);
                const double target = s >= half ? kNoObstacle : kNoObstacle * s / half;
                std::uint16_t& v = map_.at(c);
                v = static_cast<std::uint16_t>(
                    ((256 - q) * static_cast<long>(v) + q * static_cast<long>(target)) >> 8);
            });
    }
}

CoreSlamUpdate CoreSlam::update(const Pose2& odom, const RangeScan& scan,
                                const Pose2& T_robot_sensor) {
    if (!(std::abs(odom.x) <= config_.max_extent_m && std::abs(odom.y) <= config_.max_extent_m &&
          std::isfinite(odom.theta)))
        throw std::invalid_argument("CoreSlam: odometry pose is not finite or beyond max_extent_m");
    scan.validate();
    points_.clear();
    scored_.clear();
    sensor_ = Eigen::Vector2d(T_robot_sensor.x, T_robot_sensor.y);
    const double max_range = std::min(scan.range_max, config_.max_range_m);
    for (std::size_t i = 0; i < scan.size(); ++i)
        if (scan.is_hit(i) && scan.ranges[i] <= max_range)
            points_.push_back(T_robot_sensor * mapping::beam_end(scan, i, Pose2(), scan.ranges[i]));
    const std::size_t n = std::min<std::size_t>(points_.size(), config_.beams);
    for (std::size_t k = 0; k < n; ++k) scored_.push_back(points_[k * points_.size() / n]);

    CoreSlamUpdate result;
    result.returns = static_cast<int>(points_.size());
    Pose2 pose = odom;
    if (last_odom_) {
        localization::OdometryDelta d = localization::odometry_delta(*last_odom_, odom);
        if (std::abs(d.trans) > config_.max_odom_jump_m ||
            std::abs(normalize_angle(d.rot1 + d.rot2)) > config_.max_odom_jump_rad) {
            d = {};
            result.odometry_jump = true;
        }
        pose = localization::apply_delta(trajectory_.back(), d);
        if (scored_.size() >= 8) {
            // tinySLAM III: random-mutation hill climbing from the odometry's prediction.
            std::normal_distribution<double> normal(0.0, 1.0);
            double best = score(pose), sxy = config_.sigma_xy_m, sth = config_.sigma_theta_rad;
            int failures = 0;
            for (int it = 0; it < config_.iterations; ++it) {
                const Pose2 c(pose.x + sxy * normal(rng_), pose.y + sxy * normal(rng_),
                              pose.theta + sth * normal(rng_));
                const double v = score(c);
                if (v < best) {
                    best = v, pose = c, failures = 0;
                } else if (++failures >= config_.failures_before_halving) {
                    sxy *= 0.5, sth *= 0.5, failures = 0;
                }
            }
            result.matched = true;
            result.score = best;
        }
    }
    last_odom_ = odom;
    integrate(pose);
    trajectory_.push_back(pose);
    result.pose = pose;
    return result;
}

}  // namespace monoscan::slam
