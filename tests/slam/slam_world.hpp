#pragma once
// A tiny hand-built world for the SLAM tests: walls as line segments (an 8 m x 6 m room with
// an L-shaped wall and a pillar, so that no two poses see the same scan), exact ray casting
// against them, and a loop through the room.

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"

namespace monoscan::slam::testing {

struct Segment {
    Eigen::Vector2d a, b;
};

inline std::vector<Segment> make_world() {
    using V = Eigen::Vector2d;
    std::vector<Segment> w = {
        {V(0, 0), V(8, 0)},         {V(8, 0), V(8, 6)},     {V(8, 6), V(0, 6)},
        {V(0, 6), V(0, 0)},         {V(2.5, 2), V(5.5, 2)}, {V(2.5, 2), V(2.5, 4)},
        {V(6.5, 4.2), V(7, 4.2)},   {V(7, 4.2), V(7, 4.7)}, {V(7, 4.7), V(6.5, 4.7)},
        {V(6.5, 4.7), V(6.5, 4.2)}, {V(0, 4.5), V(1, 6)}};
    return w;
}

/// A 40 m corridor, 2 m wide, with a post every 3 m on alternating sides.
inline std::vector<Segment> make_corridor() {
    using V = Eigen::Vector2d;
    std::vector<Segment> w = {{V(0, 0), V(40, 0)}, {V(0, 2), V(40, 2)}, {V(0, 0), V(0, 2)}};
    for (int k = 1; k < 13; ++k) {
        const double x = 3.0 * k, y = k % 2 ? 0.0 : 1.8;
        w.push_back({V(x, y), V(x, y + 0.2)});
        w.push_back({V(x, y + 0.2), V(x + 0.2, y + 0.2)});
    }
    return w;
}

/// Exact ranges from `pose` (the first wall along each beam) over a field of view centred on
/// the heading.
inline RangeScan cast_fov(const std::vector<Segment>& world, const Pose2& pose, int beams,
                          double fov_rad, double range_max) {
    RangeScan s;
    s.angle_min = -fov_rad / 2;
    s.angle_increment = fov_rad / (beams - 1);
    s.range_min = 0.05;
    s.range_max = range_max;
    const Eigen::Vector2d o(pose.x, pose.y);
    for (int i = 0; i < beams; ++i) {
        const double a = pose.theta + s.angle(static_cast<std::size_t>(i));
        const Eigen::Vector2d d(std::cos(a), std::sin(a));
        double best = std::numeric_limits<double>::infinity();
        for (const Segment& w : world) {
            const Eigen::Vector2d e = w.b - w.a;
            const double den = d.x() * e.y() - d.y() * e.x();
            if (std::abs(den) < 1e-12) continue;
            const Eigen::Vector2d q = w.a - o;
            const double t = (q.x() * e.y() - q.y() * e.x()) / den;
            const double u = (q.x() * d.y() - q.y() * d.x()) / den;
            if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
        }
        s.ranges.push_back(best <= range_max ? static_cast<float>(best)
                                             : std::numeric_limits<float>::infinity());
    }
    return s;
}

/// Exact ranges from `pose`, 180 degrees.
inline RangeScan cast(const std::vector<Segment>& world, const Pose2& pose, int beams = 181,
                      double range_max = 20.0) {
    return cast_fov(world, pose, beams, std::numbers::pi, range_max);
}

/// A loop around the L-shaped wall, about 0.25 m and 10 degrees between poses, back to the
/// start.
inline std::vector<Pose2> make_loop() {
    std::vector<Pose2> poses;
    const std::vector<Eigen::Vector2d> corners = {{1.2, 1.0}, {6.8, 1.0}, {6.8, 3.2},
                                                  {4.0, 5.0}, {1.5, 5.0}, {1.2, 1.0}};
    for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
        const Eigen::Vector2d a = corners[k], b = corners[k + 1];
        const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
        const int steps = static_cast<int>(std::ceil((b - a).norm() / 0.25));
        for (int i = 0; i < steps; ++i) {
            const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
            poses.emplace_back(p.x(), p.y(), heading);
        }
    }
    return poses;
}

}  // namespace monoscan::slam::testing
