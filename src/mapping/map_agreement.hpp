#pragma once
// How well a built map matches a true one: among the cells both maps know (free or occupied)
// within `radius_m` of the robot's path, the fraction whose state agrees. The maps may have
// different geometries; the true map is read at each estimated cell's centre.

#include <vector>

#include <Eigen/Core>

#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"

namespace monoscan::mapping {

struct MapAgreement {
    std::size_t compared = 0;  ///< cells known in both maps within the radius
    std::size_t agreeing = 0;
    std::size_t occupied_compared = 0;  ///< of those, cells occupied in the true map
    std::size_t occupied_agreeing = 0;
    double fraction() const { return compared ? double(agreeing) / double(compared) : 0.0; }
};

MapAgreement map_agreement(const OccupancyGrid& estimate, const MappingConfig& estimate_config,
                           const OccupancyGrid& truth, const MappingConfig& truth_config,
                           const std::vector<Eigen::Vector2d>& path_m, double radius_m);

}  // namespace monoscan::mapping
