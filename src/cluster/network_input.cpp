#include "cluster/network_input.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace monoscan::cluster {

void NetworkInputConfig::validate() const {
    if (max_depth_mm <= 0 || max_depth_mm > 65535) {
        throw std::invalid_argument("NetworkInputConfig.max_depth_mm must be in 1..65535");
    }
    if (common_fov.width < 0 || common_fov.height < 0) {
        throw std::invalid_argument("NetworkInputConfig.common_fov has a negative size");
    }
}

namespace {

std::string size_text(const cv::Mat& m) {
    return std::to_string(m.cols) + "x" + std::to_string(m.rows);
}

void check_single(const cv::Mat& m, const cv::Mat& colour, const char* name) {
    if (m.type() != CV_16UC1) {
        throw std::invalid_argument(std::string(name) + " image must be 16-bit single-channel");
    }
    if (m.size() != colour.size()) {
        throw std::invalid_argument(std::string(name) + " image is " + size_text(m) +
                                    ", the colour image " + size_text(colour));
    }
}

}  // namespace

cv::Mat prepare_network_input(const RgbdIrImages& images, const NetworkInputConfig& config) {
    config.validate();
    if (images.colour.empty() || images.colour.type() != CV_8UC3) {
        throw std::invalid_argument("colour image must be 8-bit, 3 channels");
    }
    if (images.depth_mm.empty()) throw std::invalid_argument("the frame has no depth image");
    check_single(images.depth_mm, images.colour, "depth");
    const bool has_ir = !images.infrared.empty();
    if (has_ir) check_single(images.infrared, images.colour, "infrared");

    const cv::Rect whole(0, 0, images.colour.cols, images.colour.rows);
    const cv::Rect fov = config.common_fov.empty() ? whole : (config.common_fov & whole);
    if (fov.empty()) throw std::invalid_argument("common_fov lies outside the image");

    std::vector<cv::Mat> channels;
    cv::Mat bgr;
    images.colour(fov).convertTo(bgr, CV_32F, 1.0 / 255.0);
    cv::split(bgr, channels);

    // Zeltner 3.2.2: out-of-range depth values are ambiguities; they become 0 ("no reading").
    cv::Mat depth;
    images.depth_mm(fov).convertTo(depth, CV_32F);
    depth.setTo(0.0f, depth > static_cast<double>(config.max_depth_mm));
    channels.push_back(depth / static_cast<double>(config.max_depth_mm));

    if (has_ir) {
        cv::Mat ir;
        images.infrared(fov).convertTo(ir, CV_32F, 1.0 / 65535.0);
        channels.push_back(ir);
    }
    cv::Mat out;
    cv::merge(channels, out);
    return out;
}

}  // namespace monoscan::cluster
