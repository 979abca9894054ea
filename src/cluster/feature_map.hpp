#pragma once
// The feature space the ClusterBuilders work in (Zeltner 3.2.3): one feature vector per cell of
// a frame's grid. The autoencoder's encoder gives one per 8x8 pixel cell (its three 2x2 poolings
// of the thesis's four stacks leave 1/8 of the resolution); any other encoder may be plugged in
// through FeatureEncoder.

#include <cstddef>
#include <span>
#include <vector>

namespace monoscan::cluster {

struct FeatureMap {
    int rows = 0;               ///< cells down the frame
    int cols = 0;               ///< cells across the frame
    int dim = 0;                ///< floats per cell
    int cell_px = 8;            ///< a cell's edge in pixels of the prepared input
    std::vector<float> values;  ///< rows * cols * dim, cell-major: cell (r, c) at (r*cols + c)*dim

    FeatureMap() = default;
    /// A map of zeros; throws std::invalid_argument on a non-positive size.
    FeatureMap(int rows, int cols, int dim, int cell_px);

    [[nodiscard]] bool empty() const { return rows == 0 || cols == 0 || dim == 0; }
    [[nodiscard]] std::size_t cells() const {
        return static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
    }
    [[nodiscard]] std::span<float> at(int row, int col);
    [[nodiscard]] std::span<const float> at(int row, int col) const;
    /// Throws std::invalid_argument naming what is wrong: a size that does not match values,
    /// or a value that is NaN or infinite.
    void validate() const;
};

}  // namespace monoscan::cluster
