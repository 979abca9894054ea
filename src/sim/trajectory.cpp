#include "sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/random.hpp"

namespace monoscan::sim {

void TrajectoryConfig::validate() const {
    auto require = [](bool ok, const char* field) {
        if (!ok)
            throw std::invalid_argument(std::string("trajectory: ") + field + " must be positive");
    };
    require(rate_hz > 0.0, "rate_hz");
    require(speed_mps > 0.0, "speed_mps");
    require(turn_rate_rps > 0.0, "turn_rate_rps");
    require(robot_radius_m > 0.0, "robot_radius_m");
    require(margin_m >= 0.0, "margin_m");
    require(lookahead_m > 0.0, "lookahead_m");
    require(robot_height_m > 0.0, "robot_height_m");
}

std::vector<Pose2> waypoint_trajectory(const std::vector<Eigen::Vector2d>& waypoints,
                                       const TrajectoryConfig& config, int frames) {
    config.validate();
    if (frames < 1) throw std::invalid_argument("trajectory: frames must be at least 1");
    std::vector<Eigen::Vector2d> path;
    for (const auto& p : waypoints)
        if (path.empty() || (p - path.back()).norm() > 1e-3) path.push_back(p);
    if (path.size() >= 2 && (path.front() - path.back()).norm() <= 1e-3) path.pop_back();
    if (path.size() < 2)
        throw std::invalid_argument("trajectory: waypoints need at least two distinct points");
    const double dt = 1.0 / config.rate_hz;
    const double step = config.speed_mps * dt, turn = config.turn_rate_rps * dt;
    Eigen::Vector2d pos = path[0];
    std::size_t target = 1;
    double heading = std::atan2(path[1].y() - pos.y(), path[1].x() - pos.x());
    std::vector<Pose2> poses;
    poses.reserve(static_cast<std::size_t>(frames));
    poses.emplace_back(pos.x(), pos.y(), heading);
    while (static_cast<int>(poses.size()) < frames) {
        Eigen::Vector2d to = path[target] - pos;
        if (to.norm() < 1e-6) {  // reached: aim at the next waypoint (cyclic)
            target = (target + 1) % path.size();
            continue;
        }
        const double error = normalize_angle(std::atan2(to.y(), to.x()) - heading);
        if (std::abs(error) > 1e-6) {
            heading = normalize_angle(heading + std::clamp(error, -turn, turn));
        } else {
            pos += to * std::min(1.0, step / to.norm());
        }
        poses.emplace_back(pos.x(), pos.y(), heading);
    }
    return poses;
}

std::vector<Pose2> wander_trajectory(const Scene& scene, const Pose2& start,
                                     const TrajectoryConfig& config, int frames,
                                     std::uint64_t seed) {
    config.validate();
    if (frames < 1) throw std::invalid_argument("trajectory: frames must be at least 1");
    const double clear = config.robot_radius_m + config.margin_m;
    auto clearance = [&](const Eigen::Vector2d& p) {
        return scene.distance_to_obstacle(p, config.robot_height_m);
    };
    auto way_ahead = [&](const Eigen::Vector2d& p, double heading) {
        // Points ahead only: the current clearance must not stop the robot turning away.
        double worst = std::numeric_limits<double>::infinity();
        const Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
        for (int k = 1; k <= 4; ++k)
            worst = std::min(worst, clearance(p + dir * (config.lookahead_m * k / 4.0)));
        return worst;
    };
    const Eigen::Vector2d start_xy(start.x, start.y);
    if (clearance(start_xy) < config.robot_radius_m) {
        // Say which obstacle and by how much, so a world file can be fixed.
        const int near = scene.nearest_obstacle(start_xy, config.robot_height_m);
        std::ostringstream why;
        why << "trajectory: the start pose (" << start.x << ", " << start.y << ") is "
            << clearance(start_xy) << " m from " << scene.item_name(near)
            << ", closer than the robot radius " << config.robot_radius_m << " m";
        throw std::invalid_argument(why.str());
    }
    Rng rng(seed);
    const double dt = 1.0 / config.rate_hz;
    Eigen::Vector2d pos(start.x, start.y);
    double heading = start.theta, turn_sign = 0.0, drift = 0.0;
    std::vector<Pose2> poses;
    poses.emplace_back(pos.x(), pos.y(), heading);
    while (static_cast<int>(poses.size()) < frames) {
        if (turn_sign == 0.0 && way_ahead(pos, heading) < clear) {
            // Blocked: turn toward the side with more room, and keep turning until clear.
            const double left = way_ahead(pos, heading + 0.8),
                         right = way_ahead(pos, heading - 0.8);
            turn_sign = left >= right ? 1.0 : -1.0;
        }
        if (turn_sign != 0.0) {
            heading = normalize_angle(heading + turn_sign * config.turn_rate_rps * dt);
            if (way_ahead(pos, heading) >= clear + 0.05 && rng.uniform() < 0.5) turn_sign = 0.0;
        } else {
            // A slowly varying curvature makes the path wander (Ornstein-Uhlenbeck-like).
            drift = 0.9 * drift + 0.1 * rng.normal() * 1.5;
            heading = normalize_angle(heading + drift * config.turn_rate_rps * dt * 0.5);
            const Eigen::Vector2d next =
                pos + config.speed_mps * dt * Eigen::Vector2d(std::cos(heading), std::sin(heading));
            if (clearance(next) >= config.robot_radius_m) pos = next;
        }
        poses.emplace_back(pos.x(), pos.y(), heading);
    }
    return poses;
}

}  // namespace monoscan::sim
