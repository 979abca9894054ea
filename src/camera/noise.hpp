#pragma once
// Pixel noise of a camera's frames: how much it is, and darker copies of a frame that keep it.
//
// Why the copies need it: after a camera's tone curve (gamma about 2.2) shot noise is nearly the
// same number of 8-bit levels at any brightness (the curve's slope falls as the noise grows), so
// a frame taken with half the exposure is darker but not less noisy. Scaling a frame's values by
// g < 1 scales its noise by g as well; a training copy made that way has cleaner floor and walls
// than a truly darker frame, and the texture features (variances, Laws filters) tell them apart.

#include <cstdint>

#include <opencv2/core.hpp>

namespace monoscan::camera {

/// Standard deviation of the white pixel noise per channel, in the image's levels (8-bit, 1 or
/// 3 channels). Immerkær's mask [1 -2 1; -2 4 -2; 1 -2 1] (J. Immerkær, "Fast Noise Variance
/// Estimation", CVIU 64(2), 1996) cancels planes, linear ramps and edges along the rows or the
/// columns, and its response to white noise of sigma has a standard deviation of 6 sigma.
/// Immerkær averages |response| over the whole image, so texture and corners count as noise.
/// Here the response's root mean square is taken per 16x16 block and the median block gives
/// the estimate: texture that covers less than half of the image moves it little (+7 % when
/// it covers a third, test Noise.TextureOnLessThanHalfTheFrameHardlyCounts), more than half
/// raises it. Throws std::invalid_argument for other images or one smaller than 3x3.
cv::Scalar estimate_noise_sigma(const cv::Mat& image);

/// `out` = image * gain (rounded, saturated, as cv::Mat::convertTo) plus zero-mean Gaussian
/// noise of sigma[c] * sqrt(1 - gain^2) in channel c, so that a frame whose noise is `sigma`
/// keeps it when darkened: g * n has sigma g * s, and g^2 s^2 + (1 - g^2) s^2 = s^2.
/// Deterministic for a seed. Throws std::invalid_argument unless 0 < gain <= 1 and the image
/// is 8-bit with 1 or 3 channels.
void darken_keeping_noise(const cv::Mat& image, double gain, const cv::Scalar& sigma,
                          std::uint64_t seed, cv::Mat& out);

}  // namespace monoscan::camera
