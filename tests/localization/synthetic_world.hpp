#pragma once
// A small hand-built world for the localization tests: a 6 m x 4 m room (5 cm cells) with an
// L-shaped obstacle and a box, so no two poses see the same scan; and a ray caster that makes
// exact scans in it.

#include <cmath>
#include <limits>
#include <numbers>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "mapping/log_odds_update.hpp"
#include "mapping/ray_casting.hpp"

namespace monoscan::localization::testing {

inline mapping::OccupancyGrid make_room() {
    const mapping::GridGeometry g(0.05, Eigen::Vector2d(-0.5, -0.5), 140, 100);
    mapping::OccupancyGrid grid(g, -3.0f);  // free
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
            const Eigen::Vector2d p = g.center_of({x, y});
            const bool wall = p.x() < 0.0 || p.y() < 0.0 || p.x() > 6.0 || p.y() > 4.0;
            const bool outside = p.x() < -0.2 || p.y() < -0.2 || p.x() > 6.2 || p.y() > 4.2;
            const bool ell = (p.x() > 1.0 && p.x() < 1.3 && p.y() > 2.5 && p.y() < 4.0) ||
                             (p.x() > 1.0 && p.x() < 2.5 && p.y() > 2.5 && p.y() < 2.8);
            const bool box = p.x() > 4.0 && p.x() < 4.6 && p.y() > 0.8 && p.y() < 1.2;
            if (outside)
                grid.at({x, y}) = 0.0f;  // unknown
            else if (wall || ell || box)
                grid.at({x, y}) = 3.0f;
        }
    return grid;
}

/// Exact scan from `pose` in `grid`: the distance to the first occupied cell along each beam,
/// plus half a cell, since a map built from scans puts surfaces at occupied cell centres.
inline RangeScan cast_scan(const mapping::OccupancyGrid& grid, const Pose2& pose, int beams,
                           double fov_rad, double range_max) {
    RangeScan s;
    s.angle_min = -fov_rad / 2;
    s.angle_increment = beams > 1 ? fov_rad / (beams - 1) : 0.0;
    s.range_min = 0.05;
    s.range_max = range_max;
    for (int i = 0; i < beams; ++i) {
        const double a = pose.theta + s.angle(i);
        const Eigen::Vector2d from(pose.x, pose.y);
        const Eigen::Vector2d to = from + range_max * Eigen::Vector2d(std::cos(a), std::sin(a));
        float range = std::numeric_limits<float>::infinity();
        mapping::traverse_segment(grid.geometry(), from, to,
                                  [&](mapping::CellIndex c, double enter, double) {
                                      if (std::isinf(range) && grid.value_or_fill(c) > 1.0f)
                                          range = static_cast<float>(std::max(enter + 0.025, 0.06));
                                  });
        s.ranges.push_back(range);
    }
    return s;
}

}  // namespace monoscan::localization::testing
