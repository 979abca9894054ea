#include "segment/mask_boundary.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace monoscan::segment {

std::vector<float> boundary_from_mask(const Mask& mask) {
    if (mask.width <= 0 || mask.height <= 0 ||
        mask.data.size() != static_cast<std::size_t>(mask.width) * mask.height) {
        throw std::invalid_argument("boundary_from_mask: the mask is empty or its size is wrong");
    }
    const float none = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> rows(static_cast<std::size_t>(mask.width), none);
    for (int c = 0; c < mask.width; ++c) {
        for (int r = mask.height - 1; r >= 0; --r) {
            const std::uint8_t v = mask.at(r, c);
            if (v == Mask::kTraversable) continue;
            // An unknown pixel ends the known floor without a known obstacle: no boundary.
            if (v != Mask::kUnknown) rows[c] = static_cast<float>(r);
            break;
        }
    }
    return rows;
}

std::vector<float> boundary_from_probability(const cv::Mat& probability, float threshold) {
    if (probability.empty() || probability.type() != CV_32FC1) {
        throw std::invalid_argument(
            "boundary_from_probability: the traversability image is empty or not CV_32FC1");
    }
    const float none = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> rows(static_cast<std::size_t>(probability.cols), none);
    std::vector<std::uint8_t> ended(rows.size(), 0);
    std::size_t open = rows.size();
    // Row by row from the bottom (cache-friendly), until every column has ended.
    for (int r = probability.rows - 1; r >= 0 && open > 0; --r) {
        const float* p = probability.ptr<float>(r);
        for (std::size_t c = 0; c < rows.size(); ++c) {
            if (ended[c] || p[c] >= threshold) continue;  // NaN >= t is false: handled below
            ended[c] = 1;
            --open;
            // An unknown pixel ends the known floor without a known obstacle: no boundary.
            if (!std::isnan(p[c])) rows[c] = static_cast<float>(r);
        }
    }
    return rows;
}

Mask mask_from_boundary(const std::vector<int>& columns, const std::vector<float>& rows, int width,
                        int height) {
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("mask_from_boundary: the image size must be positive");
    if (columns.size() != rows.size())
        throw std::invalid_argument("mask_from_boundary: columns and rows differ in length");
    Mask mask(width, height, Mask::kUnknown);
    for (std::size_t i = 0; i < columns.size(); ++i) {
        const int c = columns[i];
        if (c < 0 || c >= width)
            throw std::invalid_argument("mask_from_boundary: column " + std::to_string(c) +
                                        " is outside the image");
        if (std::isnan(rows[i])) continue;
        for (int r = 0; r < height; ++r)
            mask.at(r, c) = static_cast<float>(r) > rows[i] ? Mask::kTraversable : Mask::kObstacle;
    }
    return mask;
}

}  // namespace monoscan::segment
