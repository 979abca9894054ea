#pragma once
// A picture of a traversability image over its frame: traversable green, obstacle red, in
// proportion to P(traversable); unknown (NaN) pixels are left as they are, darkened.

#include <opencv2/core.hpp>

namespace monoscan::io {

/// Blends `probability` (CV_32FC1) over `bgr` (CV_8UC3, same size). Throws
/// std::invalid_argument on a wrong type or size.
cv::Mat probability_picture(const cv::Mat& bgr, const cv::Mat& probability);

}  // namespace monoscan::io
