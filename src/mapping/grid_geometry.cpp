#include "mapping/grid_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace monoscan::mapping {

GridGeometry::GridGeometry(double resolution_m, Eigen::Vector2d origin_m, int width, int height)
    : resolution_(resolution_m), origin_(origin_m), width_(width), height_(height) {
    if (!(resolution_m > 0.0) || !std::isfinite(resolution_m))
        throw std::invalid_argument("GridGeometry: resolution must be > 0");
    if (width < 0 || height < 0) throw std::invalid_argument("GridGeometry: negative size");
    if (!origin_m.allFinite()) throw std::invalid_argument("GridGeometry: origin not finite");
}

CellIndex GridGeometry::cell_of(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_)),
            static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_))};
}

Eigen::Vector2d GridGeometry::center_of(CellIndex c) const {
    return origin_ + resolution_ * Eigen::Vector2d(c.x + 0.5, c.y + 0.5);
}

GridGeometry GridGeometry::grown_to_include(const Eigen::Vector2d& lo_m,
                                            const Eigen::Vector2d& hi_m, int margin_cells) const {
    if (!lo_m.allFinite() || !hi_m.allFinite())
        throw std::invalid_argument("GridGeometry::grown_to_include: box not finite");
    const CellIndex lo = cell_of(lo_m.cwiseMin(hi_m));
    const CellIndex hi = cell_of(lo_m.cwiseMax(hi_m));
    if (cell_count() > 0 && contains(lo) && contains(hi)) return *this;
    int x0 = 0, y0 = 0, x1 = width_ - 1, y1 = height_ - 1;  // new bounds, in this lattice
    if (cell_count() == 0) {
        x0 = lo.x - margin_cells;
        y0 = lo.y - margin_cells;
        x1 = hi.x + margin_cells;
        y1 = hi.y + margin_cells;
    } else {
        if (lo.x < x0) x0 = lo.x - margin_cells;
        if (lo.y < y0) y0 = lo.y - margin_cells;
        if (hi.x > x1) x1 = hi.x + margin_cells;
        if (hi.y > y1) y1 = hi.y + margin_cells;
    }
    const Eigen::Vector2d origin = origin_ + resolution_ * Eigen::Vector2d(x0, y0);
    return GridGeometry(resolution_, origin, x1 - x0 + 1, y1 - y0 + 1);
}

}  // namespace monoscan::mapping
