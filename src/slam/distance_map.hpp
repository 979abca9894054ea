#pragma once
// The map each SLAM particle matches its scans against: a truncated distance field of the
// scan end points seen so far (the likelihood field of Probabilistic Robotics 6.4, but built
// incrementally: inserting an end point lowers every cell within max_distance to its distance
// from the point, so no distance transform runs per particle and scan). Cells hold the
// distance quantised to 8 bits; reads interpolate bilinearly between cell centres, which gives
// the scan matcher a smooth surface to climb.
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
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace monoscan::slam {

class DistanceMap {
  public:
    static constexpr int kBlockBits = 5;
    static constexpr int kBlockSize = 1 << kBlockBits;  ///< cells along a block's edge
    static constexpr std::uint8_t kFar = 255;           ///< cell value at max_distance or beyond

    /// Cells of `resolution_m` on a lattice with a corner at the world origin; end points
    /// influence cells up to `max_distance_m` away. `max_extent_m`: points further than this
    /// from the origin are dropped (a bound on the memory a corrupt pose can claim). Throws
    /// std::invalid_argument for non-positive or non-finite values or max_distance_m under
    /// one cell.
    DistanceMap(double resolution_m, double max_distance_m, double max_extent_m = 5000.0);

    double resolution() const { return resolution_; }
    double max_distance() const { return max_distance_; }

    /// Distance (metres) from the world point to the nearest inserted end point, bilinear
    /// between cell centres, saturated at max_distance() (also where nothing was inserted).
    float distance(double x_m, double y_m) const;

    /// Inserts an obstacle point. Returns false (and changes nothing) when it lies outside
    /// max_extent_m or is not finite. The point's position inside its cell is kept to 1/8 cell.
    bool add_point(double x_m, double y_m);

    /// The quantised value of cell (ix, iy) (kFar for cells never reached).
    std::uint8_t cell(int ix, int iy) const;
    /// Distance that a cell value stands for, metres.
    float value_to_distance(std::uint8_t v) const { return static_cast<float>(v) * value_step_; }

    /// Blocks this map holds (allocated, shared or not).
    std::size_t block_count() const;
    /// Distinct blocks held by all the maps together (memory in use: count * block_bytes()).
    static std::size_t distinct_blocks(const std::vector<const DistanceMap*>& maps);
    static constexpr std::size_t block_bytes() { return kBlockSize * kBlockSize; }
    /// Cell index bounds of the block table, [x0, x1) x [y0, y1) (empty map: all 0).
    std::array<int, 4> cell_bounds() const;

  private:
    using Block = std::array<std::uint8_t, kBlockSize * kBlockSize>;
    /// The block at block coordinates (bx, by) for writing: allocated, unshared, and the table
    /// grown to hold it. nullptr when it lies beyond max_extent.
    std::uint8_t* writable_block(int bx, int by);
    const std::uint8_t* block_or_null(int bx, int by) const {
        const int tx = bx - bx0_, ty = by - by0_;
        if (tx < 0 || ty < 0 || tx >= bw_ || ty >= bh_) return nullptr;
        const Block* b = table_[static_cast<std::size_t>(ty) * bw_ + tx].get();
        return b ? b->data() : nullptr;
    }
    std::uint8_t read(int ix, int iy) const {
        const std::uint8_t* b = block_or_null(ix >> kBlockBits, iy >> kBlockBits);
        return b ? b[((iy & (kBlockSize - 1)) << kBlockBits) | (ix & (kBlockSize - 1))] : kFar;
    }

    double resolution_, inv_resolution_, max_distance_;
    float value_step_;  ///< metres per quantisation step
    int radius_cells_;  ///< kernel half width
    int max_block_;     ///< |block coordinate| limit from max_extent
    /// Kernels for the 8 x 8 sub-cell positions of a point, each (2r+1)^2 values, row-major.
    std::shared_ptr<const std::vector<std::uint8_t>> kernels_;
    std::vector<std::shared_ptr<Block>> table_;  ///< bw_ x bh_, row-major
    int bx0_ = 0, by0_ = 0, bw_ = 0, bh_ = 0;
};

}  // namespace monoscan::slam
