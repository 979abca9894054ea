#pragma once
// Tiny networks and frames for the autoencoder's tests: each test runs in milliseconds.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "autoencoder/autoencoder.hpp"

namespace monoscan::autoencoder::testing {

/// Four stacks of one convolution each: still one vector per 8x8 cell.
inline Architecture tiny_architecture(int channels = 4) {
    Architecture a;
    a.channels = channels;
    a.convs_per_stack = {1, 1, 1, 1};
    a.filters = {4, 4, 6, 6};
    return a;
}

/// A "scene": a floor-like lower half and a few blocks of colour at depths, every value in
/// [0, 1] as prepare_network_input gives them; frames of one seed differ by a shift.
inline std::vector<cv::Mat> tiny_frames(int count, int rows, int cols, int channels,
                                        std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<cv::Mat> frames;
    for (int f = 0; f < count; ++f) {
        cv::Mat m(rows, cols, CV_32FC(channels), cv::Scalar::all(0.0));
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < cols; ++c) {
                float* px = m.ptr<float>(r) + static_cast<std::ptrdiff_t>(c) * channels;
                const bool floor = r >= rows / 2;
                px[0] = floor ? 0.3f : 0.7f;
                px[1] = floor ? 0.5f : 0.6f;
                px[2] = floor ? 0.4f : 0.2f;
                px[3] = floor
                            ? 0.2f + 0.5f * static_cast<float>(rows - r) / static_cast<float>(rows)
                            : 0.8f;
                if (channels == 5) px[4] = floor ? 0.6f : 0.3f;
            }
        }
        for (int b = 0; b < 3; ++b) {
            const int side = std::min({8, rows, cols});
            const int x = static_cast<int>(u(rng) * static_cast<float>(cols - side));
            const int y = static_cast<int>(u(rng) * static_cast<float>(rows - side));
            // Every channel of the block set on its own (cv::Scalar has only four).
            cv::Mat sub = m(cv::Rect(x, y, side, side));
            std::vector<cv::Mat> planes;
            cv::split(sub, planes);
            for (cv::Mat& plane : planes) plane.setTo(u(rng));
            cv::merge(planes, sub);
        }
        frames.push_back(m);
    }
    return frames;
}

/// Training settings for tiny frames: whole frames, a few epochs, no early stop.
inline TrainingConfig tiny_training(int epochs = 15) {
    TrainingConfig t;
    t.max_epochs = epochs;
    t.patience = epochs;
    t.crop_px = 16;
    t.crops_per_frame = 2;
    t.batch_size = 2;
    return t;
}

}  // namespace monoscan::autoencoder::testing
