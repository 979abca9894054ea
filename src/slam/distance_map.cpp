#include "slam/distance_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace monoscan::slam {

DistanceMap::DistanceMap(double resolution_m, double max_distance_m, double max_extent_m)
    : resolution_(resolution_m),
      inv_resolution_(1.0 / resolution_m),
      max_distance_(max_distance_m),
      max_distance_f_(static_cast<float>(max_distance_m)) {
    if (!(std::isfinite(resolution_m) && resolution_m > 0.0))
        throw std::invalid_argument("DistanceMap: resolution_m must be > 0");
    // Offsets of up to 7.5 cells fit the int8 cells (127 / 16).
    if (!(std::isfinite(max_distance_m) && max_distance_m >= resolution_m &&
          max_distance_m <= 7.0 * resolution_m))
        throw std::invalid_argument("DistanceMap: max_distance_m must be 1 to 7 cells");
    if (!(std::isfinite(max_extent_m) && max_extent_m > 0.0))
        throw std::invalid_argument("DistanceMap: max_extent_m must be > 0");
    radius_cells_ = static_cast<int>(std::ceil(max_distance_m * inv_resolution_));
    max_block_ = static_cast<int>(std::ceil(max_extent_m * inv_resolution_ / kBlockSize)) + 1;
    const double max_units = max_distance_m * inv_resolution_ * kSub;
    max_d2_ = static_cast<int>(max_units * max_units);
}

float DistanceMap::cell_distance(int ix, int iy) const {
    const Cell c = read(ix, iy);
    if (c.dx == kEmpty) return max_distance_f_;
    return static_cast<float>(std::min(max_distance_, std::hypot(c.dx, c.dy) / kSub * resolution_));
}

DistanceMap::Cell* DistanceMap::writable_block(int bx, int by) {
    if (std::abs(bx) > max_block_ || std::abs(by) > max_block_) return nullptr;
    int tx = bx - bx0_, ty = by - by0_;
    if (tx < 0 || ty < 0 || tx >= bw_ || ty >= bh_) {
        // Grow the table (pointers only) with a margin, so growth is rare.
        constexpr int kMargin = 4;
        const int x0 = bw_ ? std::min(bx0_, bx - kMargin) : bx - kMargin;
        const int y0 = bh_ ? std::min(by0_, by - kMargin) : by - kMargin;
        const int x1 = bw_ ? std::max(bx0_ + bw_, bx + kMargin + 1) : bx + kMargin + 1;
        const int y1 = bh_ ? std::max(by0_ + bh_, by + kMargin + 1) : by + kMargin + 1;
        std::vector<std::shared_ptr<Block>> table(static_cast<std::size_t>(x1 - x0) * (y1 - y0));
        for (int y = 0; y < bh_; ++y)
            for (int x = 0; x < bw_; ++x)
                table[static_cast<std::size_t>(y + by0_ - y0) * (x1 - x0) + (x + bx0_ - x0)] =
                    std::move(table_[static_cast<std::size_t>(y) * bw_ + x]);
        table_ = std::move(table);
        bx0_ = x0, by0_ = y0, bw_ = x1 - x0, bh_ = y1 - y0;
        tx = bx - bx0_, ty = by - by0_;
    }
    std::shared_ptr<Block>& block = table_[static_cast<std::size_t>(ty) * bw_ + tx];
    if (!block)
        block = std::make_shared<Block>();  // every cell empty
    else if (block.use_count() > 1)
        block = std::make_shared<Block>(*block);  // copy on write
    return block->data();
}

bool DistanceMap::add_point(double x_m, double y_m) {
    const double fx = x_m * inv_resolution_, fy = y_m * inv_resolution_;
    const double limit = (max_block_ - 1) * static_cast<double>(kBlockSize);
    if (!(std::abs(fx) < limit && std::abs(fy) < limit)) return false;
    const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
    // The point in offset units from the lower-left corner of its cell's centre grid.
    const int px = static_cast<int>(std::lround((fx - ix - 0.5) * kSub));
    const int py = static_cast<int>(std::lround((fy - iy - 0.5) * kSub));
    const int r = radius_cells_;
    constexpr int kMask = kBlockSize - 1;
    for (int dy = -r; dy <= r; ++dy) {
        const int cy = iy + dy;
        const int oy = py - dy * kSub;  // offset from that row's centres
        int cx = ix - r;
        const int cx_end = ix + r + 1;
        while (cx < cx_end) {  // one block-row segment at a time
            const int bx = cx >> kBlockBits;
            const int seg_end = std::min(cx_end, (bx + 1) << kBlockBits);
            Cell* block = writable_block(bx, cy >> kBlockBits);
            if (block) {
                Cell* row = block + ((cy & kMask) << kBlockBits);
                for (int x = cx; x < seg_end; ++x) {
                    const int ox = px - (x - ix) * kSub;
                    const int d2 = ox * ox + oy * oy;
                    if (d2 > max_d2_) continue;
                    Cell& c = row[x & kMask];
                    if (c.dx == kEmpty || d2 < c.dx * c.dx + c.dy * c.dy)
                        c = {static_cast<std::int8_t>(ox), static_cast<std::int8_t>(oy)};
                }
            }
            cx = seg_end;
        }
    }
    return true;
}

std::size_t DistanceMap::block_count() const {
    return static_cast<std::size_t>(
        std::count_if(table_.begin(), table_.end(), [](const auto& b) { return b != nullptr; }));
}

std::size_t DistanceMap::distinct_blocks(const std::vector<const DistanceMap*>& maps) {
    std::vector<const Block*> all;
    for (const DistanceMap* m : maps)
        for (const auto& b : m->table_)
            if (b) all.push_back(b.get());
    std::sort(all.begin(), all.end());
    return static_cast<std::size_t>(std::unique(all.begin(), all.end()) - all.begin());
}

std::array<int, 4> DistanceMap::cell_bounds() const {
    return {bx0_ * kBlockSize, by0_ * kBlockSize, (bx0_ + bw_) * kBlockSize,
            (by0_ + bh_) * kBlockSize};
}

}  // namespace monoscan::slam
