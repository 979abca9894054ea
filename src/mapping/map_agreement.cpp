#include "mapping/map_agreement.hpp"

#include "mapping/distance_transform.hpp"

namespace monoscan::mapping {

MapAgreement map_agreement(const OccupancyGrid& estimate, const MappingConfig& estimate_config,
                           const OccupancyGrid& truth, const MappingConfig& truth_config,
                           const std::vector<Eigen::Vector2d>& path_m, double radius_m) {
    const GridGeometry& g = estimate.geometry();
    // Cells within the radius of the path: a distance transform from the path's cells.
    std::vector<std::uint8_t> on_path(g.cell_count(), 0);
    for (const Eigen::Vector2d& p : path_m) {
        const CellIndex c = g.cell_of(p);
        if (g.contains(c)) on_path[g.offset(c)] = 1;
    }
    const std::vector<float> distance = distance_transform(on_path, g.width(), g.height());
    MapAgreement result;
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
            const CellIndex c{x, y};
            if (distance[g.offset(c)] * g.resolution() > radius_m) continue;
            const CellState e = cell_state(estimate.at(c), estimate_config);
            if (e == CellState::kUnknown) continue;
            const CellState t = cell_state(
                truth.value_or_fill(truth.geometry().cell_of(g.center_of(c))), truth_config);
            if (t == CellState::kUnknown) continue;
            ++result.compared;
            result.agreeing += e == t;
            if (t == CellState::kOccupied) {
                ++result.occupied_compared;
                result.occupied_agreeing += e == t;
            }
        }
    return result;
}

}  // namespace monoscan::mapping
