#include "drive/true_map.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace monoscan::drive {

TrueMap rasterize_true_map(const sim::Scene& scene, const TrueMapConfig& config) {
    config.validate();
    if (scene.prisms().empty())
        throw std::invalid_argument("rasterize_true_map: the scene has no obstacles");
    TrueMap out;
    out.config.resolution_m = config.resolution_m;
    out.config.validate();
    const double res = config.resolution_m;
    const Eigen::Vector2d margin(config.margin_m, config.margin_m);
    const Eigen::Vector2d lo = scene.bounds_min() - margin;
    const Eigen::Vector2d hi = scene.bounds_max() + margin;
    // Snap the origin to the lattice through (0, 0), like grids built by insertion.
    const Eigen::Vector2d origin(std::floor(lo.x() / res) * res, std::floor(lo.y() / res) * res);
    const int width = static_cast<int>(std::ceil((hi.x() - origin.x()) / res));
    const int height = static_cast<int>(std::ceil((hi.y() - origin.y()) / res));
    const mapping::GridGeometry geometry(res, origin, width, height);
    const auto occupied = static_cast<float>(out.config.log_odds_max);
    const auto free = static_cast<float>(out.config.log_odds_min);
    out.grid = mapping::OccupancyGrid(geometry, 0.0f);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Eigen::Vector2d c = geometry.center_of({x, y});
            const double d = scene.distance_to_obstacle(c, config.below_height_m);
            out.grid.at({x, y}) = d <= 0.5 * res ? occupied : free;
        }
    if (config.reachable_from) {
        const mapping::CellIndex seed = geometry.cell_of(*config.reachable_from);
        if (!geometry.contains(seed) || out.grid.at(seed) != free)
            throw std::invalid_argument("reachable_from: the point is outside the map or occupied");
        // Flood fill from the seed; free cells it does not reach become unknown.
        std::vector<unsigned char> reached(geometry.cell_count(), 0);
        std::vector<mapping::CellIndex> stack = {seed};
        reached[geometry.offset(seed)] = 1;
        while (!stack.empty()) {
            const mapping::CellIndex c = stack.back();
            stack.pop_back();
            for (const mapping::CellIndex n :
                 {mapping::CellIndex{c.x + 1, c.y}, mapping::CellIndex{c.x - 1, c.y},
                  mapping::CellIndex{c.x, c.y + 1}, mapping::CellIndex{c.x, c.y - 1}}) {
                if (!geometry.contains(n) || reached[geometry.offset(n)] || out.grid.at(n) != free)
                    continue;
                reached[geometry.offset(n)] = 1;
                stack.push_back(n);
            }
        }
        for (std::size_t i = 0; i < reached.size(); ++i)
            if (!reached[i] && out.grid.cells()[i] == free) out.grid.cells()[i] = 0.0f;
    }
    return out;
}

}  // namespace monoscan::drive
