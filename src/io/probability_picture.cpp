#include "io/probability_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace monoscan::io {

cv::Mat probability_picture(const cv::Mat& bgr, const cv::Mat& probability) {
    if (bgr.type() != CV_8UC3 || probability.type() != CV_32FC1 || bgr.size() != probability.size())
        throw std::invalid_argument(
            "probability_picture: CV_8UC3 frame and CV_32FC1 probability of one size");
    cv::Mat out(bgr.size(), CV_8UC3);
    for (int v = 0; v < bgr.rows; ++v) {
        const auto* in = bgr.ptr<cv::Vec3b>(v);
        const float* p = probability.ptr<float>(v);
        auto* o = out.ptr<cv::Vec3b>(v);
        for (int u = 0; u < bgr.cols; ++u) {
            if (std::isnan(p[u])) {
                o[u] = in[u] * 0.5;
                continue;
            }
            const double t = std::clamp(static_cast<double>(p[u]), 0.0, 1.0);
            const cv::Vec3d overlay(0.0, 255.0 * t, 255.0 * (1.0 - t));
            for (int k = 0; k < 3; ++k)
                o[u][k] = cv::saturate_cast<std::uint8_t>(0.5 * in[u][k] + 0.5 * overlay[k]);
        }
    }
    return out;
}

}  // namespace monoscan::io
