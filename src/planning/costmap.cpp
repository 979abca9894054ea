#include "planning/costmap.hpp"

#include <algorithm>

#include "mapping/distance_transform.hpp"

namespace monoscan::planning {

Costmap make_costmap(const mapping::OccupancyGrid& grid, const mapping::MappingConfig& thresholds,
                     const PlanningConfig& config) {
    config.validate();
    thresholds.validate();
    Costmap costmap;
    costmap.geometry = grid.geometry();
    const std::size_t n = costmap.geometry.cell_count();
    std::vector<std::uint8_t> occupied(n, 0), unknown(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const mapping::CellState s = mapping::cell_state(grid.cells()[k], thresholds);
        occupied[k] = s == mapping::CellState::kOccupied;
        unknown[k] = s == mapping::CellState::kUnknown;
    }
    const std::vector<float> distance =
        mapping::distance_transform(occupied, costmap.geometry.width(), costmap.geometry.height());
    const double res = costmap.geometry.resolution();
    costmap.penalty.resize(n);
    costmap.clearance_m.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double d = distance[k] * res;  // cell centre to obstacle cell centre
        costmap.clearance_m[k] = static_cast<float>(d);
        if (occupied[k] || d < config.robot_radius_m ||
            (unknown[k] && config.unknown_is_obstacle)) {
            costmap.penalty[k] = Costmap::kBlocked;
        } else if (config.safety_margin_m > 0.0) {
            const double band = (d - config.robot_radius_m) / config.safety_margin_m;
            costmap.penalty[k] = static_cast<float>(std::clamp(1.0 - band, 0.0, 1.0));
        } else {
            costmap.penalty[k] = 0.0f;
        }
    }
    return costmap;
}

}  // namespace monoscan::planning
