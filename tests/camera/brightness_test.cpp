#include "camera/brightness.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace monoscan::camera {
namespace {

TEST(Brightness, NormalisesADarkFrameToTheTargetMean) {
    cv::Mat dark(60, 80, CV_8UC3);
    cv::RNG rng(5);
    rng.fill(dark, cv::RNG::UNIFORM, 10, 50);
    cv::Mat out;
    const double gain = normalize_brightness(dark, out);
    EXPECT_GT(gain, 1.0);
    cv::Mat grey;
    cv::cvtColor(out, grey, cv::COLOR_BGR2GRAY);
    EXPECT_NEAR(cv::mean(grey)[0], 110.0, 2.0);
    // A black frame: the gain is clamped, nothing blows up.
    EXPECT_DOUBLE_EQ(normalize_brightness(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), out), 4.0);
    EXPECT_THROW(normalize_brightness(cv::Mat(10, 10, CV_32FC1), out), std::invalid_argument);
}

TEST(Brightness, LightmapDampingEvensOutAShadowAndKeepsHue) {
    // Left half in shadow, right half bright, the same texture everywhere.
    cv::Mat image(120, 160, CV_8UC3);
    for (int r = 0; r < image.rows; ++r)
        for (int c = 0; c < image.cols; ++c) {
            const double light = c < 80 ? 0.3 : 1.0;
            const double tex = 150 + 40 * ((r / 4 + c / 4) % 2);
            image.at<cv::Vec3b>(r, c) = cv::Vec3b(cv::saturate_cast<uchar>(0.5 * tex * light),
                                                  cv::saturate_cast<uchar>(0.8 * tex * light),
                                                  cv::saturate_cast<uchar>(tex * light));
        }
    BrightnessConfig cfg;
    cfg.lightmap_sigma_px = 8;
    cfg.lightmap_strength = 1.0;
    cv::Mat out;
    lightmap_damping(image, out, cfg);
    const cv::Rect dark_patch(20, 40, 30, 30), bright_patch(110, 40, 30, 30);
    const double before = cv::mean(image(bright_patch))[2] / cv::mean(image(dark_patch))[2];
    const double after = cv::mean(out(bright_patch))[2] / cv::mean(out(dark_patch))[2];
    EXPECT_GT(before, 3.0);
    EXPECT_LT(after, 1.2);
    // All channels scaled alike: the blue/red ratio is kept.
    EXPECT_NEAR(cv::mean(out(dark_patch))[0] / cv::mean(out(dark_patch))[2], 0.5, 0.03);
    // Strength 0 leaves the image unchanged.
    cfg.lightmap_strength = 0.0;
    lightmap_damping(image, out, cfg);
    EXPECT_EQ(cv::norm(out, image, cv::NORM_INF), 0.0);
}

TEST(Brightness, DownsampledLightmapMatchesTheFullResolutionOne) {
    // A smooth light gradient with fine texture: the lightmap is the gradient either way.
    cv::Mat image(180, 640, CV_8UC1);
    for (int r = 0; r < image.rows; ++r)
        for (int c = 0; c < image.cols; ++c)
            image.at<uchar>(r, c) = cv::saturate_cast<uchar>(40 + 0.25 * c + 30 * ((r + c) % 3));
    BrightnessConfig cfg;
    const cv::Mat full = lightmap(image, cfg);
    cfg.lightmap_downsample = 4;
    const cv::Mat fast = lightmap(image, cfg);
    ASSERT_EQ(fast.size(), full.size());
    cv::Mat diff;
    cv::absdiff(full(cv::Rect(40, 40, 560, 100)), fast(cv::Rect(40, 40, 560, 100)), diff);
    double max_diff = 0.0;
    cv::minMaxLoc(diff, nullptr, &max_diff);
    EXPECT_LT(max_diff, 2.0);  // grey levels, away from the borders
    // Damping with the downsampled factor: the same image within a few grey levels.
    cv::Mat damped_full, damped_fast;
    cfg.lightmap_downsample = 1;
    lightmap_damping(image, damped_full, cfg);
    cfg.lightmap_downsample = 4;
    lightmap_damping(image, damped_fast, cfg);
    cv::absdiff(damped_full(cv::Rect(40, 40, 560, 100)), damped_fast(cv::Rect(40, 40, 560, 100)),
                diff);
    cv::minMaxLoc(diff, nullptr, &max_diff);
    EXPECT_LE(max_diff, 3.0);
    cfg.lightmap_downsample = 0;
    EXPECT_THROW(cfg.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::camera
