#pragma once
// Grid geometry (after Cartographer's MapLimits): where a regular grid of square cells lies in
// the world, and the conversions cell <-> world. Cell (ix, iy) covers
// [origin.x + ix * resolution, origin.x + (ix + 1) * resolution) x (same for y), so iy grows
// with world y (row 0 at the bottom, as in ROS nav_msgs/OccupancyGrid). Growth keeps the
// lattice: a grown geometry's origin differs from the old one by whole cells.

#include <Eigen/Core>

namespace monoscan::mapping {

struct CellIndex {
    int x = 0;
    int y = 0;
    bool operator==(const CellIndex&) const = default;
};

class GridGeometry {
  public:
    GridGeometry() = default;
    /// Throws std::invalid_argument for resolution <= 0 or a negative size.
    GridGeometry(double resolution_m, Eigen::Vector2d origin_m, int width, int height);

    double resolution() const { return resolution_; }
    const Eigen::Vector2d& origin() const { return origin_; }  ///< lower-left corner, metres
    int width() const { return width_; }                       ///< cells along x
    int height() const { return height_; }                     ///< cells along y
    std::size_t cell_count() const { return static_cast<std::size_t>(width_) * height_; }

    /// The cell containing `point_m` (may lie outside the grid).
    CellIndex cell_of(const Eigen::Vector2d& point_m) const;
    Eigen::Vector2d center_of(CellIndex cell) const;
    bool contains(CellIndex cell) const {
        return cell.x >= 0 && cell.y >= 0 && cell.x < width_ && cell.y < height_;
    }
    bool contains(const Eigen::Vector2d& point_m) const { return contains(cell_of(point_m)); }
    /// Row-major offset, row 0 at the bottom. Precondition: contains(cell).
    std::size_t offset(CellIndex cell) const {
        return static_cast<std::size_t>(cell.y) * width_ + cell.x;
    }

    /// The smallest lattice-aligned geometry covering this one and the box [lo, hi], with
    /// `margin_cells` extra cells on every side that had to grow (an empty geometry simply
    /// becomes the box plus margin). Returns *this when the box is already inside.
    GridGeometry grown_to_include(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                                  int margin_cells) const;

    bool operator==(const GridGeometry&) const = default;

  private:
    double resolution_ = 0.05;
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
    int width_ = 0;
    int height_ = 0;
};

}  // namespace monoscan::mapping
