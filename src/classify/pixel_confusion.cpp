#include "classify/pixel_confusion.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace monoscan::classify {

void PixelConfusion::add(const cv::Mat& probability, const Mask& truth) {
    if (probability.type() != CV_32FC1 || probability.cols != truth.width ||
        probability.rows != truth.height)
        throw std::invalid_argument(
            "PixelConfusion: probability must be CV_32FC1 of the mask's size");
    for (int v = 0; v < truth.height; ++v) {
        const float* p = probability.ptr<float>(v);
        for (int u = 0; u < truth.width; ++u) {
            const std::uint8_t l = truth.at(v, u);
            if (l == Mask::kUnknown) continue;
            if (std::isnan(p[u])) {
                ++unscored;
                continue;
            }
            const std::size_t t = l == Mask::kTraversable ? 0 : 1;
            const std::size_t e = p[u] >= 0.5f ? 0 : 1;
            ++counts[t][e];
        }
    }
}

void PixelConfusion::add(const PixelConfusion& o) {
    for (std::size_t i = 0; i < 2; ++i)
        for (std::size_t j = 0; j < 2; ++j) counts[i][j] += o.counts[i][j];
    unscored += o.unscored;
}

double PixelConfusion::accuracy() const {
    const long n = total();
    return n ? static_cast<double>(counts[0][0] + counts[1][1]) / static_cast<double>(n)
             : std::numeric_limits<double>::quiet_NaN();
}

std::array<std::array<double, 2>, 2> PixelConfusion::rates() const {
    std::array<std::array<double, 2>, 2> r{};
    for (std::size_t i = 0; i < 2; ++i) {
        const double n = static_cast<double>(counts[i][0] + counts[i][1]);
        for (std::size_t j = 0; j < 2; ++j)
            r[i][j] = n > 0 ? static_cast<double>(counts[i][j]) / n
                            : std::numeric_limits<double>::quiet_NaN();
    }
    return r;
}

}  // namespace monoscan::classify
