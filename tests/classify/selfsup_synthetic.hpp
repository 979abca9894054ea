#pragma once
// Small synthetic frames for the self-supervised classifiers' tests: an obstacle region above a
// floor region, told apart by colour, by texture, or by neither.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/mask.hpp"

namespace monoscan::classify::testing {

enum class Difference { kColour, kTexture, kNone };

/// 96x64 BGR frame: rows < split obstacle, rows >= split floor. kColour: red obstacle, blue
/// floor; kTexture: the same hues in the same shares, in checkerboards of
/// different sizes;
/// kNone: both the same.
inline cv::Mat frame(Difference d, int split = 32, int seed = 1) {
    cv::Mat hsv(64, 96, CV_8UC3);
    cv::RNG rng(static_cast<std::uint64_t>(seed));
    for (int v = 0; v < hsv.rows; ++v)
        for (int u = 0; u < hsv.cols; ++u) {
            const bool floor = v >= split;
            int h = 100, s = 150;
            if (d == Difference::kColour && !floor) h = 5, s = 200;
            // Texture: the same two hues in equal shares, a fine checkerboard on the floor and
            // a coarse one (8 px squares) on the obstacle: equal histograms, other frequencies.
            if (d == Difference::kTexture) {
                const int cell = floor ? 2 : 8;
                h = ((u / cell + v / cell) % 2) ? 80 : 120;
            }
            h += static_cast<int>(rng.gaussian(2.0));
            s += static_cast<int>(rng.gaussian(5.0));
            hsv.at<cv::Vec3b>(v, u) = cv::Vec3b(cv::saturate_cast<std::uint8_t>((h + 180) % 180),
                                                cv::saturate_cast<std::uint8_t>(s), 160);
        }
    cv::Mat bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    return bgr;
}

inline Mask labels(int split = 32, int width = 96, int height = 64) {
    Mask m(width, height, Mask::kTraversable);
    for (int v = 0; v < split; ++v)
        for (int u = 0; u < width; ++u) m.at(v, u) = Mask::kObstacle;
    return m;
}

}  // namespace monoscan::classify::testing
