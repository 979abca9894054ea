#pragma once
// The likelihood field of a map (Probabilistic Robotics 6.4): for every cell, the distance to
// the nearest surface cell (an occupied cell with a non-occupied 4-neighbour), precomputed once
// with an exact Euclidean distance transform and saturated at max_distance_m. Points outside the
// map read max_distance_m. Also keeps the list of free cells, from which global localization draws
// its initial particles.

#include <cstddef>
#include <span>
#include <vector>

#include "mapping/config.hpp"
#include "mapping/grid_geometry.hpp"
#include "mapping/log_odds_update.hpp"

namespace monoscan::localization {

class LikelihoodField {
  public:
    /// Cells are occupied / free by `thresholds`' occupied_thresh / free_thresh. Throws
    /// std::invalid_argument for max_distance_m <= 0.
    LikelihoodField(const mapping::OccupancyGrid& grid, const mapping::MappingConfig& thresholds,
                    double max_distance_m);

    const mapping::GridGeometry& geometry() const { return geometry_; }
    double max_distance() const { return max_distance_m_; }

    /// Distance (metres) from the world point's cell to the nearest surface cell centre, at most
    /// max_distance(). Cheap: one cell lookup.
    float distance(double x_m, double y_m) const {
        const double fx = (x_m - origin_x_) * inv_resolution_;
        const double fy = (y_m - origin_y_) * inv_resolution_;
        if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return max_distance_f_;
        return distances_[static_cast<std::size_t>(static_cast<int>(fy)) * width_ +
                          static_cast<std::size_t>(static_cast<int>(fx))];
    }

    /// About the smallest distance() along the segment from (x0, y0) to (x1, y1): how close a
    /// ray comes to a surface, 0 when it crosses one or enters an occupied cell. Sphere
    /// tracing: each step advances by the distance read minus the cell quantisation (at least
    /// half a cell), so it is cheap in open space and does not step over a wall; within a cell
    /// of the true minimum near surfaces, possibly above it far from them (never below).
    float min_distance_along(double x0_m, double y0_m, double x1_m, double y1_m) const;

    struct Segment {
        double x0_m, y0_m, x1_m, y1_m;
    };
    /// min_distance_along of every segment into `out` (same size): the same values, bit for
    /// bit, several times faster for many rays: kTraceLanes traces step in lock-step (each is
    /// a chain of dependent loads; side by side, the loads overlap; with SSE2 two lanes share a
    /// register), and a lane whose ray is done takes the next one. Throws
    /// std::invalid_argument when the sizes differ.
    void min_distances_along(std::span<const Segment> segments, std::span<float> out) const;
    /// 64: on the MCL benchmark 8 lanes took 1.8 times as long, 32 lanes 1.15 times, 128 lanes
    /// no less (docs/spatial.md).
    static constexpr std::size_t kTraceLanes = 64;

    /// Row-major offsets of the free cells.
    const std::vector<std::size_t>& free_cells() const { return free_cells_; }
    std::size_t occupied_count() const { return occupied_count_; }
    bool is_free(double x_m, double y_m) const;

  private:
    /// The sphere traces of `count` segments on N lock-step lanes (N = 1 serves
    /// min_distance_along), N <= 64.
    template <std::size_t N>
    void trace(const Segment* segments, std::size_t count, float* out) const;

    mapping::GridGeometry geometry_;
    std::vector<float> distances_;
    /// For tracing: distances_ in cells, -1 in occupied cells (one load per step), with a
    /// border of one cell reading max_distance, so clipped rays need no bounds checks.
    std::vector<float> trace_cells_;
    std::vector<std::uint8_t> free_, occupied_;
    std::vector<std::size_t> free_cells_;
    std::size_t occupied_count_ = 0;
    double max_distance_m_ = 0.0;
    float max_distance_f_ = 0.0f;
    double origin_x_ = 0.0, origin_y_ = 0.0, inv_resolution_ = 1.0;
    int width_ = 0, height_ = 0;
};

}  // namespace monoscan::localization
