#pragma once
// The true map of a simulated world: its obstacles rasterised into an occupancy grid, the
// reference that camera-built maps are compared with (mapping/map_agreement.hpp) and that MCL
// localizes in. A cell is occupied when its centre lies within half a cell of an obstacle that
// reaches below TrueMapConfig::below_height_m (so 1.5 cm legs still mark a cell), free
// otherwise; every cell is known, unless TrueMapConfig::reachable_from is set: then free cells
// not connected to that point are unknown (log-odds 0). Occupied cells hold the config's
// log_odds_max, free ones log_odds_min, so io::write_occupancy_map writes them as 100 / 0.

#include "drive/config.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"
#include "sim/scene.hpp"

namespace monoscan::drive {

/// Grid over the scene's obstacle bounds plus `config.margin_m`, with cells of
/// `config.resolution_m` (the returned mapping config carries that resolution). Throws
/// std::invalid_argument for a bad config, a scene without obstacles, or a reachable_from
/// point outside the grid or in an occupied cell.
struct TrueMap {
    mapping::OccupancyGrid grid;
    mapping::MappingConfig config;
};
TrueMap rasterize_true_map(const sim::Scene& scene, const TrueMapConfig& config = {});

}  // namespace monoscan::drive
