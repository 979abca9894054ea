#pragma once
// Ray casting on a grid: exact traversal of every cell a segment passes through (Amanatides &
// Woo, "A fast voxel traversal algorithm", 1987), in order from the start cell to the end
// cell. For each cell the visitor gets the distances (metres, from the segment's start) at
// which the segment enters and leaves it, which the sigma-aware update rules integrate over.
// Cells the segment only touches at a corner (zero length inside) are not visited, except the
// start and end cells, which always are.

#include <cmath>
#include <limits>

#include "mapping/grid_geometry.hpp"

namespace monoscan::mapping {

/// Calls visit(CellIndex cell, double enter_m, double exit_m) for each cell on the segment
/// from `from_m` to `to_m` (world metres). Cells outside the grid are visited too: the caller
/// decides (grow the grid first, or check geometry.contains()). Returns the number of cells
/// visited.
template <class Visit>
int traverse_segment(const GridGeometry& geometry, const Eigen::Vector2d& from_m,
                     const Eigen::Vector2d& to_m, Visit&& visit) {
    const double inv_res = 1.0 / geometry.resolution();
    const Eigen::Vector2d p = (from_m - geometry.origin()) * inv_res;  // in cells
    const Eigen::Vector2d d = (to_m - from_m) * inv_res;
    const double length_m = (to_m - from_m).norm();
    CellIndex cell{static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y()))};
    const CellIndex last{static_cast<int>(std::floor(p.x() + d.x())),
                         static_cast<int>(std::floor(p.y() + d.y()))};
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const int step_x = d.x() > 0 ? 1 : -1;
    const int step_y = d.y() > 0 ? 1 : -1;
    // Parameter t in [0, 1] along the segment where the next x / y cell boundary is crossed.
    const double delta_x = d.x() != 0.0 ? 1.0 / std::abs(d.x()) : kInf;
    const double delta_y = d.y() != 0.0 ? 1.0 / std::abs(d.y()) : kInf;
    double next_x = d.x() > 0   ? (cell.x + 1 - p.x()) * delta_x
                    : d.x() < 0 ? (p.x() - cell.x) * delta_x
                                : kInf;
    double next_y = d.y() > 0   ? (cell.y + 1 - p.y()) * delta_y
                    : d.y() < 0 ? (p.y() - cell.y) * delta_y
                                : kInf;
    // After `steps` steps the cell is |steps| cells (L1) from the start, so it is the end cell
    // exactly when steps == max_steps; the count also bounds the loop if rounding makes the
    // end cell unreachable.
    const int max_steps = std::abs(last.x - cell.x) + std::abs(last.y - cell.y);
    double t = 0.0;
    int visited = 0;
    for (int steps = 0;; ++steps) {
        if (steps == max_steps) {
            visit(cell, t * length_m, length_m);
            return visited + 1;
        }
        const double t_exit = std::min(std::min(next_x, next_y), 1.0);
        if (t_exit > t || steps == 0) {  // skip cells only touched at a corner
            visit(cell, t * length_m, t_exit * length_m);
            ++visited;
        }
        t = t_exit;
        if (next_x < next_y) {
            cell.x += step_x;
            next_x += delta_x;
        } else {
            cell.y += step_y;
            next_y += delta_y;
        }
    }
}

}  // namespace monoscan::mapping
