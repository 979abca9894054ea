#include "camera/brightness.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace monoscan::camera {
namespace {

void check_image(const cv::Mat& image) {
    if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
        throw std::invalid_argument("brightness: expects an 8-bit image with 1 or 3 channels");
}

cv::Mat grey_of(const cv::Mat& image) {
    if (image.channels() == 1) return image;
    cv::Mat grey;
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    return grey;
}

}  // namespace

void BrightnessConfig::validate() const {
    auto require = [](bool ok, const char* field) {
        if (!ok) throw std::invalid_argument(std::string("brightness: invalid ") + field);
    };
    require(target_mean > 0.0 && target_mean < 255.0, "target_mean");
    require(max_gain >= 1.0 && std::isfinite(max_gain), "max_gain");
    require(lightmap_sigma_px > 0.0 && std::isfinite(lightmap_sigma_px), "lightmap_sigma_px");
    require(lightmap_strength >= 0.0 && lightmap_strength <= 1.0, "lightmap_strength");
    require(lightmap_max_factor >= 1.0 && std::isfinite(lightmap_max_factor),
            "lightmap_max_factor");
    require(lightmap_downsample >= 1 && lightmap_downsample <= 64, "lightmap_downsample");
}

double normalize_brightness(const cv::Mat& image, cv::Mat& out, const BrightnessConfig& cfg) {
    check_image(image);
    cfg.validate();
    const double mean = cv::mean(grey_of(image))[0];
    const double gain =
        std::clamp(cfg.target_mean / std::max(mean, 1e-3), 1.0 / cfg.max_gain, cfg.max_gain);
    image.convertTo(out, image.type(), gain);
    return gain;
}

namespace {

// The lightmap at 1/k of the resolution (k = cfg.lightmap_downsample > 1): area-averaged grey,
// blurred with sigma / k.
cv::Mat small_lightmap(const cv::Mat& image, const BrightnessConfig& cfg) {
    const int k = cfg.lightmap_downsample;
    cv::Mat grey, small;
    grey_of(image).convertTo(grey, CV_32F);
    cv::resize(grey, small, {(grey.cols + k - 1) / k, (grey.rows + k - 1) / k}, 0, 0,
               cv::INTER_AREA);
    const double sigma = cfg.lightmap_sigma_px / k;
    cv::GaussianBlur(small, small, {0, 0}, sigma, sigma, cv::BORDER_REFLECT);
    return small;
}

bool downsampled(const cv::Mat& image, const BrightnessConfig& cfg) {
    const int k = cfg.lightmap_downsample;
    return k > 1 && image.cols >= 2 * k && image.rows >= 2 * k;
}

}  // namespace

cv::Mat lightmap(const cv::Mat& image, const BrightnessConfig& cfg) {
    check_image(image);
    cfg.validate();
    cv::Mat map;
    if (downsampled(image, cfg)) {
        cv::resize(small_lightmap(image, cfg), map, image.size(), 0, 0, cv::INTER_LINEAR);
        return map;
    }
    cv::Mat grey;
    grey_of(image).convertTo(grey, CV_32F);
    cv::GaussianBlur(grey, map, {0, 0}, cfg.lightmap_sigma_px, cfg.lightmap_sigma_px,
                     cv::BORDER_REFLECT);
    return map;
}

void lightmap_damping(const cv::Mat& image, cv::Mat& out, const BrightnessConfig& cfg) {
    check_image(image);
    cfg.validate();
    // Plagemann IV: grey, strongly smoothed copy = lightmap; brightness scaled against it.
    // Downsampled, the factor is smooth too, so it is computed small and scaled up.
    const bool small = downsampled(image, cfg);
    const cv::Mat map = small ? small_lightmap(image, cfg) : lightmap(image, cfg);
    const double mean = std::max(cv::mean(map)[0], 1.0);
    cv::Mat factor;
    cv::max(map, 1.0, factor);
    factor = mean / factor;  // > 1 in dark areas, < 1 in bright ones
    cv::pow(factor, cfg.lightmap_strength, factor);
    cv::min(factor, cfg.lightmap_max_factor, factor);
    cv::max(factor, 1.0 / cfg.lightmap_max_factor, factor);
    if (small) cv::resize(factor, factor, image.size(), 0, 0, cv::INTER_LINEAR);
    cv::Mat scaled;
    image.convertTo(scaled, CV_32F);
    if (image.channels() == 3) cv::cvtColor(factor, factor, cv::COLOR_GRAY2BGR);
    cv::multiply(scaled, factor, scaled);
    scaled.convertTo(out, image.type());
}

}  // namespace monoscan::camera
