#include "camera/noise.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace monoscan::camera {
namespace {

// A flat grey frame with white Gaussian noise of `sigma` per channel (B, G, R).
cv::Mat noisy_flat(int rows, int cols, double level, const cv::Scalar& sigma, unsigned seed) {
    cv::Mat values(rows, cols, CV_32FC3, cv::Scalar::all(level));
    cv::Mat noise(rows, cols, CV_32FC3);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0.0), sigma);
    values += noise;
    cv::Mat out;
    values.convertTo(out, CV_8UC3);
    return out;
}

// The estimate the slow obvious way: the mask summed pixel by pixel, each 16x16 block's mean
// square response, the median block (the upper of the two middle ones).
double slow_estimate(const cv::Mat& image, int channel) {
    const int k[3][3] = {{1, -2, 1}, {-2, 4, -2}, {1, -2, 1}};
    const auto response = [&](int y, int x) {
        double r = 0.0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                r += k[dy + 1][dx + 1] * image.at<cv::Vec3b>(y + dy, x + dx)[channel];
        return r;
    };
    std::vector<double> blocks;
    for (int by = 1; by + 16 <= image.rows - 1; by += 16)
        for (int bx = 1; bx + 16 <= image.cols - 1; bx += 16) {
            double sum = 0.0;
            for (int y = by; y < by + 16; ++y)
                for (int x = bx; x < bx + 16; ++x) sum += response(y, x) * response(y, x);
            blocks.push_back(sum / 256.0);
        }
    std::sort(blocks.begin(), blocks.end());
    return std::sqrt(blocks[blocks.size() / 2]) / 6.0;
}

TEST(Noise, EstimatesTheSigmaOfWhiteNoisePerChannel) {
    const cv::Mat image = noisy_flat(240, 320, 120.0, {1.5, 4.0, 13.0}, 7);
    const cv::Scalar sigma = estimate_noise_sigma(image);
    EXPECT_NEAR(sigma[0], 1.5, 0.1);
    EXPECT_NEAR(sigma[1], 4.0, 0.15);
    EXPECT_NEAR(sigma[2], 13.0, 0.4);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sigma[c], slow_estimate(image, c), 1e-4);
    // A noiseless frame has none.
    EXPECT_EQ(estimate_noise_sigma(cv::Mat(20, 20, CV_8UC1, cv::Scalar(90)))[0], 0.0);
}

TEST(Noise, TextureOnLessThanHalfTheFrameHardlyCounts) {
    // Noise of 4 everywhere, on a ramp with steps along the columns (which the mask cancels)
    // and, over the left third, a pixel-sized texture of +-40 levels, as a carpet close up.
    cv::Mat image = noisy_flat(240, 320, 100.0, cv::Scalar::all(4.0), 3);
    cv::RNG rng(5);
    for (int y = 0; y < image.rows; ++y)
        for (int x = 0; x < image.cols; ++x) {
            const int texture = x < 107 ? rng.uniform(-40, 41) : 0;
            const int ramp = x / 8 + ((x / 10) % 2 ? 30 : 0) + texture;
            for (int c = 0; c < 3; ++c) {
                uchar& v = image.at<cv::Vec3b>(y, x)[c];
                v = cv::saturate_cast<uchar>(v + ramp);
            }
        }
    const double sigma = estimate_noise_sigma(image)[1];
    EXPECT_NEAR(sigma, 4.0, 0.3);
    EXPECT_NEAR(sigma, slow_estimate(image, 1), 1e-4);
    // Immerkær's mean |response| over the whole frame, for comparison: the texture counts.
    cv::Mat green, response;
    cv::extractChannel(image, green, 1);
    const cv::Mat mask = (cv::Mat_<float>(3, 3) << 1, -2, 1, -2, 4, -2, 1, -2, 1);
    cv::filter2D(green, response, CV_32F, mask);
    const cv::Rect inner(1, 1, image.cols - 2, image.rows - 2);
    const double immerkaer =
        cv::mean(cv::abs(response(inner)))[0] * std::sqrt(std::acos(-1.0) / 2.0) / 6.0;
    EXPECT_GT(immerkaer, 2.0 * sigma);
}

TEST(Noise, ADarkenedCopyKeepsTheFramesNoise) {
    const cv::Mat image = noisy_flat(240, 320, 160.0, cv::Scalar::all(10.0), 11);
    const cv::Scalar sigma = estimate_noise_sigma(image);
    cv::Mat dark, plain;
    darken_keeping_noise(image, 0.5, sigma, 42, dark);
    image.convertTo(plain, -1, 0.5);
    EXPECT_NEAR(cv::mean(dark)[1], 80.0, 0.3);
    EXPECT_NEAR(estimate_noise_sigma(dark)[1], 10.0, 0.5);
    EXPECT_NEAR(estimate_noise_sigma(plain)[1], 5.0, 0.3);  // what scaling alone leaves
    // Deterministic for a seed, another seed another draw.
    cv::Mat again, other;
    darken_keeping_noise(image, 0.5, sigma, 42, again);
    darken_keeping_noise(image, 0.5, sigma, 43, other);
    EXPECT_EQ(cv::norm(dark, again, cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(dark, other, cv::NORM_INF), 0.0);
    // Gain 1 adds nothing.
    darken_keeping_noise(image, 1.0, sigma, 42, again);
    EXPECT_EQ(cv::norm(image, again, cv::NORM_INF), 0.0);
    // Grey frames too.
    cv::Mat grey, grey_dark;
    cv::extractChannel(image, grey, 0);
    darken_keeping_noise(grey, 0.5, estimate_noise_sigma(grey), 1, grey_dark);
    EXPECT_EQ(grey_dark.type(), CV_8UC1);
    EXPECT_NEAR(estimate_noise_sigma(grey_dark)[0], 10.0, 0.5);
}

TEST(Noise, BadInputIsRefused) {
    cv::Mat out;
    const cv::Mat image(10, 10, CV_8UC3, cv::Scalar::all(50));
    EXPECT_THROW(darken_keeping_noise(image, 1.5, cv::Scalar::all(1), 1, out),
                 std::invalid_argument);
    EXPECT_THROW(darken_keeping_noise(image, 0.0, cv::Scalar::all(1), 1, out),
                 std::invalid_argument);
    EXPECT_THROW(darken_keeping_noise(cv::Mat(10, 10, CV_32FC3), 0.5, cv::Scalar::all(1), 1, out),
                 std::invalid_argument);
    EXPECT_THROW(estimate_noise_sigma(cv::Mat(2, 10, CV_8UC1)), std::invalid_argument);
    EXPECT_THROW(estimate_noise_sigma(cv::Mat(10, 10, CV_16UC1)), std::invalid_argument);
    EXPECT_THROW(estimate_noise_sigma(cv::Mat()), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::camera
