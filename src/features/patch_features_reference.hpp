#pragma once
// Slow, obvious references of the patch features for tests and benchmarks: direct loops, no
// sums, no strips; PatchFeatureExtractor must give the same numbers.

#include <vector>

#include <opencv2/core.hpp>

#include "features/feature_set.hpp"

namespace monoscan::features {

/// Slow, obvious reference of FeatureSet::hsv_smoothing for tests: each channel convolved with
/// the size x size binomial kernel by direct loops (reflect-101 border), rounded half up.
cv::Mat binomial_smoothing(const cv::Mat& bgr, int size);

/// Slow, obvious reference for tests: converts the image (HSV from binomial_smoothing), filters it
/// by direct 3x3 loops (border: reflect-101, as OpenCV's default) and computes the moments of the
/// patch by two-pass loops in double. Same conventions as PatchFeatureExtractor.
std::vector<float> reference_patch_features(const cv::Mat& bgr, const FeatureSet& set, int x, int y,
                                            int size);

}  // namespace monoscan::features
