#include "features/patch_features_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "features/reflect101.hpp"

namespace monoscan::features {

namespace {

// PixelLaser 2.2 / Laws: L3 = [1 2 1], E3 = [-1 0 1], S3 = [-1 2 -1], applied as correlation,
// index = LawsFilter / 3 (vertical factor) and % 3 (horizontal); restated here, not shared with
// the fast extractor, so that the reference checks it.
constexpr int kLawsFactors[3][3] = {{1, 2, 1}, {-1, 0, 1}, {-1, 2, -1}};

void check_reference_image(const cv::Mat& bgr, const char* what) {
    if (bgr.empty() || bgr.type() != CV_8UC3 || bgr.cols < 3 || bgr.rows < 3)
        throw std::invalid_argument(std::string(what) + ": the image must be 8-bit BGR, >= 3x3");
}

// The share of one pixel in hue-saturation bin `bin` (0..5: hue centred on 30 * bin of OpenCV's
// 0..179 hue, 6: grey), in [0, 1], by the definition (features::Feature HsRed): the pixel's
// saturation times a triangle of one bin's half-width on the circular hue distance; grey gets
// 1 - S / 255. No integer rounding, so the extractor differs from it by at most 0.5 / 255.
double hs_bin_share(const cv::Vec3b& hsv, int bin) {
    const double sat = hsv[1] / 255.0;
    if (bin == kHsHueBins) return 1.0 - sat;
    double d = std::fabs(static_cast<double>(hsv[0]) - 30.0 * bin);
    d = std::min(d, 180.0 - d);
    return sat * std::max(0.0, 1.0 - d / 30.0);
}

}  // namespace

cv::Mat binomial_smoothing(const cv::Mat& bgr, int size) {
    check_reference_image(bgr, "binomial_smoothing");
    if (size != 1 && size != 3 && size != 5)
        throw std::invalid_argument("binomial_smoothing: size must be 1, 3 or 5");
    if (size == 1) return bgr.clone();
    static constexpr int kRow3[3] = {1, 2, 1}, kRow5[5] = {1, 4, 6, 4, 1};
    const int* w = size == 3 ? kRow3 : kRow5;
    const int half = size / 2, total = size == 3 ? 16 : 256;  // sum of the 2-D weights
    cv::Mat out(bgr.size(), CV_8UC3);
    for (int r = 0; r < bgr.rows; ++r) {
        for (int c = 0; c < bgr.cols; ++c) {
            for (int ch = 0; ch < 3; ++ch) {
                int sum = 0;
                for (int i = -half; i <= half; ++i) {
                    for (int j = -half; j <= half; ++j) {
                        sum += w[i + half] * w[j + half] *
                               bgr.at<cv::Vec3b>(reflect101(r + i, bgr.rows),
                                                 reflect101(c + j, bgr.cols))[ch];
                    }
                }
                // sum / total rounded half up.
                out.at<cv::Vec3b>(r, c)[ch] =
                    static_cast<std::uint8_t>((2 * sum + total) / (2 * total));
            }
        }
    }
    return out;
}

std::vector<float> reference_patch_features(const cv::Mat& bgr, const FeatureSet& set, int x, int y,
                                            int size) {
    check_reference_image(bgr, "reference_patch_features");
    set.validate();
    if (size <= 0 || x < 0 || y < 0 || x + size > bgr.cols || y + size > bgr.rows) {
        throw std::invalid_argument("reference_patch_features: the patch is outside the image");
    }
    cv::Mat hsv, grey;
    cv::cvtColor(binomial_smoothing(bgr, set.hsv_smoothing), hsv, cv::COLOR_BGR2HSV);
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    std::vector<float> out;
    for (const Feature f : set.features) {
        const FeatureInfo info = feature_info(f);
        std::vector<double> values;
        for (int r = y; r < y + size; ++r) {
            for (int c = x; c < x + size; ++c) {
                double v = 0.0;
                if (info.hs_bin >= 0) {
                    v = hs_bin_share(hsv.at<cv::Vec3b>(r, c), info.hs_bin);
                } else if (!info.is_laws) {
                    const int ch = static_cast<int>(info.channel);
                    v = ch < 3 ? bgr.at<cv::Vec3b>(r, c)[2 - ch] : hsv.at<cv::Vec3b>(r, c)[ch - 3];
                } else {
                    const int* vk = kLawsFactors[static_cast<int>(info.laws) / 3];
                    const int* hk = kLawsFactors[static_cast<int>(info.laws) % 3];
                    for (int i = -1; i <= 1; ++i) {
                        for (int j = -1; j <= 1; ++j) {
                            v += vk[i + 1] * hk[j + 1] *
                                 grey.at<std::uint8_t>(reflect101(r + i, grey.rows),
                                                       reflect101(c + j, grey.cols));
                        }
                    }
                }
                values.push_back(v);
            }
        }
        double mean = 0.0;
        for (const double v : values) mean += v;
        mean /= static_cast<double>(values.size());
        double m2 = 0.0, m4 = 0.0;
        for (const double v : values) {
            const double d = v - mean;
            m2 += d * d;
            m4 += d * d * d * d;
        }
        m2 /= static_cast<double>(values.size());
        m4 /= static_cast<double>(values.size());
        const double kurt = m2 > 0.0 ? m4 / (m2 * m2) : 0.0;
        out.push_back(static_cast<float>(info.moment == 1 ? mean : info.moment == 2 ? m2 : kurt));
    }
    return out;
}

}  // namespace monoscan::features
