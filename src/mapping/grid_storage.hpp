#pragma once
// Grid storage: one value of type T per cell of a GridGeometry, row-major with row 0 at the
// bottom. Cells outside the grid read as the fill value; grow_to_include() enlarges the grid
// without moving existing cells in the world (new cells get the fill value).

#include <algorithm>
#include <cassert>
#include <vector>

#include "mapping/grid_geometry.hpp"

namespace monoscan::mapping {

template <class T>
class Grid {
  public:
    Grid() = default;
    explicit Grid(GridGeometry geometry, T fill = T{})
        : geometry_(geometry), fill_(fill), cells_(geometry.cell_count(), fill) {}

    const GridGeometry& geometry() const { return geometry_; }
    const T& fill() const { return fill_; }
    std::vector<T>& cells() { return cells_; }
    const std::vector<T>& cells() const { return cells_; }

    /// Precondition: geometry().contains(cell).
    T& at(CellIndex cell) {
        assert(geometry_.contains(cell));
        return cells_[geometry_.offset(cell)];
    }
    const T& at(CellIndex cell) const {
        assert(geometry_.contains(cell));
        return cells_[geometry_.offset(cell)];
    }
    /// The fill value outside the grid.
    T value_or_fill(CellIndex cell) const {
        return geometry_.contains(cell) ? cells_[geometry_.offset(cell)] : fill_;
    }

    /// Grows (never shrinks) so that the box [lo, hi] (metres) is inside. Returns true when
    /// the grid changed.
    bool grow_to_include(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                         int margin_cells) {
        const GridGeometry grown = geometry_.grown_to_include(lo_m, hi_m, margin_cells);
        if (grown == geometry_) return false;
        std::vector<T> cells(grown.cell_count(), fill_);
        if (geometry_.cell_count() > 0) {
            // Both geometries share the lattice, so the old grid is a whole-cell offset.
            const CellIndex shift = grown.cell_of(geometry_.center_of({0, 0}));
            for (int y = 0; y < geometry_.height(); ++y) {
                const auto src =
                    cells_.begin() + static_cast<std::ptrdiff_t>(y) * geometry_.width();
                const auto dst = cells.begin() +
                                 static_cast<std::ptrdiff_t>(grown.offset({shift.x, shift.y + y}));
                std::copy(src, src + geometry_.width(), dst);
            }
        }
        geometry_ = grown;
        cells_ = std::move(cells);
        return true;
    }

  private:
    GridGeometry geometry_;
    T fill_{};
    std::vector<T> cells_;
};

}  // namespace monoscan::mapping
