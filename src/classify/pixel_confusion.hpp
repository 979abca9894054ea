#pragma once
// Per-pixel scoring of a traversability image against a mask (Maier et al. V-B: obstacle when
// P(obstacle) > 0.5, i.e. traversable when P(traversable) >= 0.5).

#include <array>

#include <opencv2/core.hpp>

#include "core/mask.hpp"

namespace monoscan::classify {

struct PixelConfusion {
    /// counts[true][predicted], index 0 = traversable, 1 = obstacle (traversable first, as the
    /// scan evaluation's `confusion`). Unknown truth pixels are not counted.
    std::array<std::array<long, 2>, 2> counts{};
    long unscored = 0;  ///< labelled pixels whose prediction is NaN (counted nowhere else)

    void add(const cv::Mat& probability, const Mask& truth);  ///< CV_32FC1 of the mask's size
    void add(const PixelConfusion& other);
    long total() const { return counts[0][0] + counts[0][1] + counts[1][0] + counts[1][1]; }
    double accuracy() const;  ///< (TT + OO) / total; NaN when empty
    /// Row-normalised rates (each true class sums to 1; NaN for an empty row).
    std::array<std::array<double, 2>, 2> rates() const;
};

}  // namespace monoscan::classify
