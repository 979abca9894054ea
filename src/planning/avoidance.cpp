#include "planning/avoidance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace monoscan::planning {

VelocityCommand avoid_obstacles(const RangeScan& scan, const PlanningConfig& config,
                                double goal_bearing_rad) {
    config.validate();
    scan.validate();
    const double half_width = config.robot_radius_m + config.safety_margin_m;
    double ahead = std::numeric_limits<double>::infinity();  // nearest obstacle in the corridor
    double left = 0.0, right = 0.0;                          // repulsion from each side, 0..1
    double room_left = 0.0, room_right = 0.0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const double a = scan.angle(i);
        const bool hit = scan.is_hit(i);
        if (!hit && !scan.is_free(i)) continue;
        const double r = hit ? scan.ranges[i] : scan.range_max;
        (a >= 0 ? room_left : room_right) += r;
        if (!hit) continue;
        const double x = r * std::cos(a), y = r * std::sin(a);
        if (x > 0.0 && std::abs(y) < half_width) ahead = std::min(ahead, x);
        // Closer obstacles push harder; the push fades out at slow_distance.
        const double push = std::clamp(1.0 - r / config.slow_distance_m, 0.0, 1.0);
        (a >= 0 ? left : right) = std::max(a >= 0 ? left : right, push);
    }
    VelocityCommand cmd;
    if (ahead < config.stop_distance_m) {
        cmd.blocked = true;
        cmd.linear_mps = 0.0;
        // Turn in place towards the side that shows more free space.
        cmd.angular_rps = room_left >= room_right ? config.max_turn_rps : -config.max_turn_rps;
        return cmd;
    }
    const double slow = std::clamp(
        (ahead - config.stop_distance_m) / (config.slow_distance_m - config.stop_distance_m), 0.0,
        1.0);
    cmd.linear_mps = config.max_speed_mps * slow;
    const double turn = config.goal_gain * goal_bearing_rad +
                        config.max_turn_rps * (right - left);  // away from the nearer side
    cmd.angular_rps = std::clamp(turn, -config.max_turn_rps, config.max_turn_rps);
    return cmd;
}

}  // namespace monoscan::planning
