#pragma once
// A per-pixel traversability label image, stored row-major. Values follow the dataset format:
// 255 traversable, 0 obstacle, 128 unknown.

#include <cstdint>
#include <vector>

namespace monoscan {

struct Mask {
    static constexpr std::uint8_t kTraversable = 255;
    static constexpr std::uint8_t kObstacle = 0;
    static constexpr std::uint8_t kUnknown = 128;

    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> data;  ///< width * height labels, row-major

    Mask() = default;
    Mask(int width_px, int height_px, std::uint8_t fill = kUnknown)
        : width(width_px),
          height(height_px),
          data(static_cast<std::size_t>(width_px) * height_px, fill) {}

    std::uint8_t& at(int row, int col) { return data[static_cast<std::size_t>(row) * width + col]; }
    std::uint8_t at(int row, int col) const {
        return data[static_cast<std::size_t>(row) * width + col];
    }
    bool empty() const { return data.empty(); }
};

}  // namespace monoscan
