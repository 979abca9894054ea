#pragma once
// A planning costmap from an occupancy grid, inflated with an exact Euclidean distance
// transform (Self-supervised obstacle detection for humanoid navigation, IV-E: distance
// transform, then A*). Per cell: +inf where the robot cannot be (an occupied cell, or one
// closer than robot_radius to it, or unknown when unknown_is_obstacle), else a penalty in
// [0, 1] that falls linearly across the safety band beyond the radius.

#include <limits>
#include <vector>

#include "mapping/config.hpp"
#include "mapping/grid_geometry.hpp"
#include "mapping/log_odds_update.hpp"
#include "planning/config.hpp"

namespace monoscan::planning {

struct Costmap {
    static constexpr float kBlocked = std::numeric_limits<float>::infinity();

    mapping::GridGeometry geometry;
    std::vector<float> penalty;      ///< per cell: kBlocked or [0, 1]
    std::vector<float> clearance_m;  ///< distance to the nearest occupied cell, metres

    bool traversable(mapping::CellIndex c) const {
        return geometry.contains(c) && penalty[geometry.offset(c)] != kBlocked;
    }
};

/// Classifies the grid's cells with `thresholds` and inflates the occupied ones. Validates
/// the planning config.
Costmap make_costmap(const mapping::OccupancyGrid& grid, const mapping::MappingConfig& thresholds,
                     const PlanningConfig& config);

}  // namespace monoscan::planning
