#include "slam/distance_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace monoscan::slam {

namespace {
constexpr int kSub = 8;  // sub-cell positions per axis of an inserted point
}

DistanceMap::DistanceMap(double resolution_m, double max_distance_m, double max_extent_m)
    : resolution_(resolution_m),
      inv_resolution_(1.0 / resolution_m),
      max_distance_(max_distance_m) {
    if (!(std::isfinite(resolution_m) && resolution_m > 0.0))
        throw std::invalid_argument("DistanceMap: resolution_m must be > 0");
    if (!(std::isfinite(max_distance_m) && max_distance_m >= resolution_m))
        throw std::invalid_argument("DistanceMap: max_distance_m must be >= the resolution");
    if (!(std::isfinite(max_extent_m) && max_extent_m > 0.0))
        throw std::invalid_argument("DistanceMap: max_extent_m must be > 0");
    if (max_distance_m > 64.0 * resolution_m)
        throw std::invalid_argument("DistanceMap: max_distance_m must be <= 64 cells");
    value_step_ = static_cast<float>(max_distance_m / kFar);
    radius_cells_ = static_cast<int>(std::ceil(max_distance_m * inv_resolution_));
    max_block_ = static_cast<int>(std::ceil(max_extent_m * inv_resolution_ / kBlockSize)) + 1;
    const int side = 2 * radius_cells_ + 1;
    auto kernels = std::make_shared<std::vector<std::uint8_t>>(
        static_cast<std::size_t>(kSub * kSub * side * side));
    auto out = kernels->begin();
    for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) {
            const double px = (sx + 0.5) / kSub, py = (sy + 0.5) / kSub;  // in the cell
            for (int dy = -radius_cells_; dy <= radius_cells_; ++dy)
                for (int dx = -radius_cells_; dx <= radius_cells_; ++dx) {
                    const double d = std::hypot(dx + 0.5 - px, dy + 0.5 - py) * resolution_;
                    *out++ = static_cast<std::uint8_t>(
                        std::min<long>(kFar, std::lround(d / max_distance_ * kFar)));
                }
        }
    kernels_ = std::move(kernels);
}

float DistanceMap::distance(double x_m, double y_m) const {
    const double fx = x_m * inv_resolution_ - 0.5, fy = y_m * inv_resolution_ - 0.5;
    if (!(std::abs(fx) < 1e9 && std::abs(fy) < 1e9)) return static_cast<float>(max_distance_);
    const double flx = std::floor(fx), fly = std::floor(fy);
    const int ix = static_cast<int>(flx), iy = static_cast<int>(fly);
    const float tx = static_cast<float>(fx - flx), ty = static_cast<float>(fy - fly);
    const float v00 = read(ix, iy), v10 = read(ix + 1, iy);
    const float v01 = read(ix, iy + 1), v11 = read(ix + 1, iy + 1);
    const float bottom = v00 + (v10 - v00) * tx, top = v01 + (v11 - v01) * tx;
    return (bottom + (top - bottom) * ty) * value_step_;
}

std::uint8_t DistanceMap::cell(int ix, int iy) const { return read(ix, iy); }

std::uint8_t* DistanceMap::writable_block(int bx, int by) {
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
    if (!block) {
        block = std::make_shared<Block>();
        block->fill(kFar);
    } else if (block.use_count() > 1) {
        block = std::make_shared<Block>(*block);  // copy on write
    }
    return block->data();
}

bool DistanceMap::add_point(double x_m, double y_m) {
    const double fx = x_m * inv_resolution_, fy = y_m * inv_resolution_;
    const double limit = (max_block_ - 1) * static_cast<double>(kBlockSize);
    if (!(std::abs(fx) < limit && std::abs(fy) < limit)) return false;
    const double flx = std::floor(fx), fly = std::floor(fy);
    const int ix = static_cast<int>(flx), iy = static_cast<int>(fly);
    const int sx = std::min(kSub - 1, static_cast<int>((fx - flx) * kSub));
    const int sy = std::min(kSub - 1, static_cast<int>((fy - fly) * kSub));
    const int r = radius_cells_, side = 2 * r + 1;
    const std::uint8_t* kernel =
        kernels_->data() + static_cast<std::size_t>((sy * kSub + sx) * side * side);
    constexpr int kMask = kBlockSize - 1;
    for (int dy = -r; dy <= r; ++dy, kernel += side) {
        const int cy = iy + dy;
        int cx = ix - r;
        const int cx_end = ix + r + 1;
        while (cx < cx_end) {  // one block-row segment at a time
            const int bx = cx >> kBlockBits;
            const int seg_end = std::min(cx_end, (bx + 1) << kBlockBits);
            std::uint8_t* block = writable_block(bx, cy >> kBlockBits);
            if (block) {
                std::uint8_t* row = block + ((cy & kMask) << kBlockBits);
                for (int x = cx; x < seg_end; ++x) {
                    const std::uint8_t k = kernel[x - (ix - r)];
                    std::uint8_t& c = row[x & kMask];
                    if (k < c) c = k;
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
