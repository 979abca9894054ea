#pragma once
// Ground-truth floor boundary from a traversability mask: per column, the row of the first
// non-traversable pixel going up from the bottom (the convention of the dataset's truth CSV).

#include <vector>

#include <opencv2/core.hpp>

#include "core/mask.hpp"

namespace monoscan::segment {

/// One entry per column (index = column). Going up from the bottom row, the row of the first
/// pixel that is not traversable (value != 255); NaN when the whole column is traversable, or
/// when that first pixel is unknown (128): then the transition is not known. Throws
/// std::invalid_argument when the mask is empty or its data size is not width * height.
std::vector<float> boundary_from_mask(const Mask& mask);

/// The boundary of a traversability image (classify::PixelClassifier): per column, going up
/// from the bottom row, the row of the first pixel whose P(traversable) is below `threshold`.
/// NaN when the column is traversable to the top, or when the first pixel that is not
/// traversable is unknown (NaN), as boundary_from_mask treats unknown. `probability` is
/// CV_32FC1; throws std::invalid_argument otherwise or when it is empty.
std::vector<float> boundary_from_probability(const cv::Mat& probability, float threshold = 0.5f);

/// The inverse of boundary_from_mask, for a scanner's boundary: in column columns[i] the pixels
/// below rows[i] are traversable and the rest obstacle; a NaN row (no boundary found) leaves
/// the column unknown, and so does every column not in `columns`. Rows may be fractional (a
/// pixel counts as below when its row is greater). Throws std::invalid_argument on a bad size,
/// columns and rows of different lengths, or a column outside the image.
Mask mask_from_boundary(const std::vector<int>& columns, const std::vector<float>& rows, int width,
                        int height);

}  // namespace monoscan::segment
