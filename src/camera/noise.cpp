#include "camera/noise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace monoscan::camera {
namespace {

void check_image(const cv::Mat& image, const char* what) {
    if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
        throw std::invalid_argument(std::string(what) +
                                    ": expects an 8-bit image with 1 or 3 channels");
}

// Immerkær's mask: the sum of its squared weights is 36, so the response to white noise of
// sigma has a standard deviation of 6 sigma.
constexpr double kMaskNoiseGain = 6.0;
constexpr int kBlockSize = 16;  // responses per block side

}  // namespace

cv::Scalar estimate_noise_sigma(const cv::Mat& image) {
    check_image(image, "estimate_noise_sigma");
    if (image.rows < 3 || image.cols < 3)
        throw std::invalid_argument("estimate_noise_sigma: the image is smaller than 3x3");
    const cv::Mat mask = (cv::Mat_<float>(3, 3) << 1, -2, 1, -2, 4, -2, 1, -2, 1);
    // The mask sees whole windows only away from the border; the blocks tile that interior
    // (one block when it is smaller than a block), the remainder rows and columns left out.
    const cv::Rect interior(1, 1, image.cols - 2, image.rows - 2);
    const int bw = std::min(kBlockSize, interior.width), bh = std::min(kBlockSize, interior.height);
    const cv::Size blocks(interior.width / bw, interior.height / bh);
    const cv::Rect tiled(0, 0, blocks.width * bw, blocks.height * bh);
    std::vector<cv::Mat> planes;
    cv::split(image, planes);
    cv::Scalar sigma;
    cv::Mat response, squares, block_means;
    std::vector<float> means;
    for (std::size_t c = 0; c < planes.size(); ++c) {
        cv::filter2D(planes[c], response, CV_32F, mask);
        const cv::Mat inner = response(interior)(tiled);
        cv::multiply(inner, inner, squares);
        // INTER_AREA at a whole-number factor averages each block exactly.
        cv::resize(squares, block_means, blocks, 0.0, 0.0, cv::INTER_AREA);
        means.assign(block_means.begin<float>(), block_means.end<float>());
        const auto mid = means.begin() + static_cast<std::ptrdiff_t>(means.size() / 2);
        std::nth_element(means.begin(), mid, means.end());
        sigma[static_cast<int>(c)] = std::sqrt(static_cast<double>(*mid)) / kMaskNoiseGain;
    }
    return sigma;
}

void darken_keeping_noise(const cv::Mat& image, double gain, const cv::Scalar& sigma,
                          std::uint64_t seed, cv::Mat& out) {
    check_image(image, "darken_keeping_noise");
    if (!(gain > 0.0 && gain <= 1.0))
        throw std::invalid_argument("darken_keeping_noise: gain must be in (0, 1]");
    const double keep = std::sqrt(1.0 - gain * gain);
    cv::Mat values;
    image.convertTo(values, CV_32F, gain);
    cv::Mat noise(image.size(), values.type());
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0.0), sigma * keep);
    values += noise;
    values.convertTo(out, image.type());  // rounds and saturates at 0 and 255
}

}  // namespace monoscan::camera
