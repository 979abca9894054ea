#pragma once
// A synthetic two-texture frame for tests: a noisy "carpet" floor below a known boundary and a
// smooth "wall" above it. Shared by the segment and pipeline tests.

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "core/camera_model.hpp"

namespace monoscan::testing {

struct SyntheticScene {
    cv::Mat bgr;
    std::vector<float> boundary;  ///< first non-floor row per column
};

/// Boundary row = base_row + amplitude * sin(2 pi c / width); rows <= boundary are wall.
inline SyntheticScene make_scene(int width, int height, double base_row, double amplitude,
                                 unsigned seed) {
    SyntheticScene s;
    s.bgr.create(height, width, CV_8UC3);
    s.boundary.resize(static_cast<std::size_t>(width));
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> carpet(-45, 45), wall(-4, 4);
    for (int c = 0; c < width; ++c) {
        s.boundary[c] = static_cast<float>(
            std::lround(base_row + amplitude * std::sin(2.0 * M_PI * c / width)));
    }
    const auto clamp8 = [](int v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); };
    for (int r = 0; r < height; ++r) {
        for (int c = 0; c < width; ++c) {
            cv::Vec3b& p = s.bgr.at<cv::Vec3b>(r, c);
            if (static_cast<float>(r) <= s.boundary[c]) {
                const int n = wall(rng);
                p = cv::Vec3b(clamp8(170 + n), clamp8(180 + n), clamp8(190 + n));
            } else {
                const int n = carpet(rng);
                p = cv::Vec3b(clamp8(70 + n), clamp8(90 + n + wall(rng)), clamp8(120 + n));
            }
        }
    }
    return s;
}

/// The camera the pipeline and io tests scan 160 x 120 scenes with: 0.3 m high, pitched 0.35 rad.
inline CameraModel scene_camera() {
    CameraModel cam;
    cam.width = 160;
    cam.height = 120;
    cam.fx = cam.fy = 130.0;
    cam.cx = 79.5;
    cam.cy = 59.5;
    cam.mounting.height_m = 0.3;
    cam.mounting.pitch_rad = 0.35;
    return cam;
}

}  // namespace monoscan::testing
