#pragma once
// The map each SLAM particle matches its scans against: for every cell, the scan end point
// nearest to its centre (within max_distance), stored as an offset from the centre in 1/16
// cells, as GMapping keeps the mean of the end points in each cell for sub-cell accuracy. A
// read takes the cell of the query point and returns the exact distance from the query to
// that cell's point, saturated at max_distance: the likelihood field of Probabilistic
// Robotics 6.4, but built incrementally (inserting a point updates the cells within
// max_distance), so no distance transform runs per particle and scan, and it is zero at the
// points themselves (a bilinear read of a distance grid is not: at a cell corner it reads
// 0.7 cells, which flattens the likelihood's peak).
//
// Storage is copy-on-write by blocks of 32 x 32 cells: copying a map copies only a table of
// shared block pointers, and a block is duplicated the first time a copy writes into it while
// another map still holds it. Particles that descend from one ancestor thus share all of the
// map they have not changed since (Grisetti et al. 2007, IV: the maps of the particles are the
// memory bottleneck; GMapping shares them through a tree of scans, we share the cells).
//
// Thread safety: distinct maps may be read and written from different threads even when they
// share blocks (a shared block is never written; the reference counts are atomic). One map
// must not be written from two threads.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace monoscan::slam {

class DistanceMap {
  public:
    static constexpr int kBlockBits = 5;
    static constexpr int kBlockSize = 1 << kBlockBits;  ///< cells along a block's edge
    /// A cell's nearest point, offset from the cell centre in 1/16 cells; dx == kEmpty: none.
    struct Cell {
        std::int8_t dx = kEmpty, dy = 0;
    };
    static constexpr std::int8_t kEmpty = -128;
    static constexpr int kSub = 16;  ///< offset units per cell

    /// Cells of `resolution_m` on a lattice with a corner at the world origin; end points
    /// influence cells up to `max_distance_m` away. `max_extent_m`: points further than this
    /// from the origin are dropped (a bound on the memory a corrupt pose can claim). Throws
    /// std::invalid_argument for non-positive or non-finite values or max_distance_m outside
    /// [1, 7] cells.
    DistanceMap(double resolution_m, double max_distance_m, double max_extent_m = 5000.0);

    double resolution() const { return resolution_; }
    double max_distance() const { return max_distance_; }

    /// Distance (metres) from the world point to the point its cell holds (about the nearest
    /// inserted point), saturated at max_distance() (also where nothing was inserted).
    float distance(double x_m, double y_m) const {
        const double fx = x_m * inv_resolution_, fy = y_m * inv_resolution_;
        if (!(std::abs(fx) < 1e9 && std::abs(fy) < 1e9)) return max_distance_f_;
        const double flx = std::floor(fx), fly = std::floor(fy);
        const Cell c = read(static_cast<int>(flx), static_cast<int>(fly));
        if (c.dx == kEmpty) return max_distance_f_;
        // Offsets from the query to the stored point, in cells.
        const double ox = (c.dx + 0.5 * kSub) / kSub - (fx - flx);
        const double oy = (c.dy + 0.5 * kSub) / kSub - (fy - fly);
        const auto d = static_cast<float>(std::sqrt(ox * ox + oy * oy) * resolution_);
        return d < max_distance_f_ ? d : max_distance_f_;
    }

    /// Inserts an obstacle point. Returns false (and changes nothing) when it lies outside
    /// max_extent_m or is not finite. The point's position is kept to 1/16 cell.
    bool add_point(double x_m, double y_m);

    /// Distance from the centre of cell (ix, iy) to its point, metres (max_distance() if none).
    float cell_distance(int ix, int iy) const;

    /// Blocks this map holds (allocated, shared or not).
    std::size_t block_count() const;
    /// Distinct blocks held by all the maps together (memory in use: count * block_bytes()).
    static std::size_t distinct_blocks(const std::vector<const DistanceMap*>& maps);
    static constexpr std::size_t block_bytes() { return sizeof(Block); }
    /// Cell index bounds of the block table, [x0, x1) x [y0, y1) (empty map: all 0).
    std::array<int, 4> cell_bounds() const;

  private:
    using Block = std::array<Cell, kBlockSize * kBlockSize>;
    /// The block at block coordinates (bx, by) for writing: allocated, unshared, and the table
    /// grown to hold it. nullptr when it lies beyond max_extent.
    Cell* writable_block(int bx, int by);
    const Cell* block_or_null(int bx, int by) const {
        const int tx = bx - bx0_, ty = by - by0_;
        if (tx < 0 || ty < 0 || tx >= bw_ || ty >= bh_) return nullptr;
        const Block* b = table_[static_cast<std::size_t>(ty) * bw_ + tx].get();
        return b ? b->data() : nullptr;
    }
    Cell read(int ix, int iy) const {
        const Cell* b = block_or_null(ix >> kBlockBits, iy >> kBlockBits);
        return b ? b[((iy & (kBlockSize - 1)) << kBlockBits) | (ix & (kBlockSize - 1))] : Cell{};
    }

    double resolution_, inv_resolution_, max_distance_;
    float max_distance_f_;
    int radius_cells_;  ///< cells within max_distance of a point: this far from its cell
    int max_block_;     ///< |block coordinate| limit from max_extent
    int max_d2_;        ///< (max_distance in offset units)^2
    std::vector<std::shared_ptr<Block>> table_;  ///< bw_ x bh_, row-major
    int bx0_ = 0, by0_ = 0, bw_ = 0, bh_ = 0;
};

}  // namespace monoscan::slam
