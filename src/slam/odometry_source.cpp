#include "slam/odometry_source.hpp"

#include <algorithm>
#include <stdexcept>

namespace monoscan::slam {

std::vector<Pose2> interpolate_poses(const std::vector<double>& stamps,
                                     const std::vector<Pose2>& poses,
                                     const std::vector<double>& at) {
    if (stamps.empty() || stamps.size() != poses.size())
        throw std::invalid_argument("interpolate_poses: need as many stamps as poses (>= 1)");
    if (!std::is_sorted(stamps.begin(), stamps.end()))
        throw std::invalid_argument("interpolate_poses: stamps must not decrease");
    std::vector<Pose2> out;
    out.reserve(at.size());
    for (double t : at) {
        const auto it = std::upper_bound(stamps.begin(), stamps.end(), t);
        if (it == stamps.begin()) {
            out.push_back(poses.front());
            continue;
        }
        if (it == stamps.end()) {
            out.push_back(poses.back());
            continue;
        }
        const auto k = static_cast<std::size_t>(it - stamps.begin());
        const double span = stamps[k] - stamps[k - 1];
        const double a = span > 0 ? (t - stamps[k - 1]) / span : 1.0;
        const Pose2& p = poses[k - 1];
        const Pose2& q = poses[k];
        out.emplace_back(p.x + a * (q.x - p.x), p.y + a * (q.y - p.y),
                         p.theta + a * normalize_angle(q.theta - p.theta));
    }
    return out;
}

bool poses_move(const std::vector<Pose2>& poses) {
    for (const Pose2& p : poses)
        if (p.x != poses.front().x || p.y != poses.front().y || p.theta != poses.front().theta)
            return true;
    return false;
}

}  // namespace monoscan::slam
