#pragma once
// The HSV smoothing of PatchFeatureExtractor (FeatureSet::hsv_smoothing): the 3x3 or 5x5
// binomial kernel ([1 2 1] or [1 4 6 4 1], outer product) on an 8-bit BGR image, reflect-101 at
// the image's borders, rounded half up. That is what cv::GaussianBlur computes for these sizes
// with sigma 0 (in exact fixed point), but only for the rows asked for: the search prepares the
// frame a chunk of rows at a time, and OpenCV's blur of a row range needs margin rows on both
// sides, which it smooths too and throws away.
//
// Exact in 16 bits: a horizontal sum is at most 16 x 255 and the 2-D sum before rounding at most
// 256 x 255 + 128 < 2^16, so the row loops vectorise in 16-bit lanes (AVX2 where the CPU has it,
// binomial_rows.cpp). Tests compare the result with the slow reference, binomial_smoothing
// (patch_features.hpp), and with cv::GaussianBlur.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace monoscan::features {

/// Rows [row_begin, row_end) of `dst` (same size as `bgr`, CV_8UC3, allocated by the caller)
/// become those rows of the size x size binomial smoothing of the whole of `bgr` (size 3 or 5;
/// bgr CV_8UC3, at least 3 x 3). Other rows of dst are not touched. `scratch` is reused between
/// calls (size x 3 x width values). Throws std::invalid_argument on a bad size, type or range.
void binomial_smooth_rows(const cv::Mat& bgr, int size, int row_begin, int row_end, cv::Mat& dst,
                          std::vector<std::uint16_t>& scratch);

}  // namespace monoscan::features
