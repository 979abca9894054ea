#pragma once
// Brightness preprocessing: gain normalisation for dark (or over-bright) frames, and the
// lightmap damping of Plagemann et al. IV: a grey, strongly blurred copy of the image (the
// lightmap) gives each pixel's local brightness; the image is scaled against it so dark areas
// are brightened and bright areas darkened, which steadies edge and colour features under
// uneven light. Both work on 8-bit images with 1 or 3 channels; all channels of a pixel are
// scaled by one factor, so hue and saturation are kept (HSV value is scaled).

#include <opencv2/core.hpp>

namespace monoscan::camera {

struct BrightnessConfig {
    double target_mean = 110.0;       ///< grey mean (0..255) a normalised frame is scaled to
    double max_gain = 4.0;            ///< the gain is clamped to [1 / max_gain, max_gain]
    double lightmap_sigma_px = 25.0;  ///< Gaussian blur of the lightmap ("strongly smoothed")
    /// 0 = no damping, 1 = every pixel scaled to the image's mean brightness.
    double lightmap_strength = 0.7;
    double lightmap_max_factor = 3.0;  ///< per-pixel factor clamped to [1/x, x]
    /// > 1: the lightmap is blurred at 1/k of the resolution (area-averaged, sigma / k) and
    /// scaled back up bilinearly; a blur this strong loses nothing by it and costs ~k^3 less.
    int lightmap_downsample = 1;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// Scales the image so its grey mean becomes cfg.target_mean (clamped gain). Returns the gain.
double normalize_brightness(const cv::Mat& image, cv::Mat& out, const BrightnessConfig& cfg = {});

/// The lightmap: grey copy blurred with cfg.lightmap_sigma_px (CV_32F, 0..255).
cv::Mat lightmap(const cv::Mat& image, const BrightnessConfig& cfg = {});

/// Plagemann IV lightmap damping: out = image * (mean(L) / L)^strength per pixel.
void lightmap_damping(const cv::Mat& image, cv::Mat& out, const BrightnessConfig& cfg = {});

}  // namespace monoscan::camera
