#include "cluster/feature_map.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace monoscan::cluster {

FeatureMap::FeatureMap(int rows_, int cols_, int dim_, int cell_px_)
    : rows(rows_), cols(cols_), dim(dim_), cell_px(cell_px_) {
    if (rows <= 0 || cols <= 0 || dim <= 0 || cell_px <= 0) {
        throw std::invalid_argument("FeatureMap: rows, cols, dim and cell_px must be positive");
    }
    values.assign(cells() * static_cast<std::size_t>(dim), 0.0f);
}

std::span<float> FeatureMap::at(int row, int col) {
    return {values.data() + (static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
                             static_cast<std::size_t>(col)) *
                                static_cast<std::size_t>(dim),
            static_cast<std::size_t>(dim)};
}

std::span<const float> FeatureMap::at(int row, int col) const {
    return {values.data() + (static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
                             static_cast<std::size_t>(col)) *
                                static_cast<std::size_t>(dim),
            static_cast<std::size_t>(dim)};
}

void FeatureMap::validate() const {
    if (rows < 0 || cols < 0 || dim < 0 || cell_px <= 0) {
        throw std::invalid_argument("FeatureMap: negative size or non-positive cell_px");
    }
    if (values.size() != cells() * static_cast<std::size_t>(dim)) {
        throw std::invalid_argument("FeatureMap: " + std::to_string(values.size()) +
                                    " values for " + std::to_string(rows) + "x" +
                                    std::to_string(cols) + " cells of " + std::to_string(dim));
    }
    for (const float v : values) {
        if (!std::isfinite(v)) throw std::invalid_argument("FeatureMap: a value is not finite");
    }
}

}  // namespace monoscan::cluster
