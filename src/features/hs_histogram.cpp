#include "features/hs_histogram.hpp"

#include "features/feature_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace monoscan::features {

namespace {
void check_bins(int hue_bins, int sat_bins) {
    if (hue_bins < 2 || hue_bins > 180 || sat_bins < 2 || sat_bins > 256)
        throw std::invalid_argument("hue bins must be in [2, 180], saturation bins in [2, 256]");
}
}  // namespace

HsHistogram hs_histogram(const cv::Mat& hsv, const cv::Mat& select, int hue_bins, int sat_bins) {
    if (hsv.type() != CV_8UC3) throw std::invalid_argument("hs_histogram: hsv must be CV_8UC3");
    if (!select.empty() && (select.type() != CV_8UC1 || select.size() != hsv.size()))
        throw std::invalid_argument("hs_histogram: select must be CV_8UC1 of the image's size");
    check_bins(hue_bins, sat_bins);
    HsHistogram h;
    h.hue.assign(static_cast<std::size_t>(hue_bins), 0.0);
    h.saturation.assign(static_cast<std::size_t>(sat_bins), 0.0);
    for (int v = 0; v < hsv.rows; ++v) {
        const auto* px = hsv.ptr<cv::Vec3b>(v);
        const std::uint8_t* sel = select.empty() ? nullptr : select.ptr<std::uint8_t>(v);
        for (int u = 0; u < hsv.cols; ++u) {
            if (sel && !sel[u]) continue;
            h.hue[static_cast<std::size_t>(hue_bin(std::min<int>(px[u][0], 179), hue_bins))] += 1;
            h.saturation[static_cast<std::size_t>(sat_bin(px[u][1], sat_bins))] += 1;
            h.pixels += 1;
        }
    }
    return h;
}

std::vector<double> smooth_normalise(const std::vector<double>& counts, double sigma_bins,
                                     bool circular) {
    if (!(sigma_bins >= 0.0)) throw std::invalid_argument("sigma_bins must be >= 0");
    const int n = static_cast<int>(counts.size());
    std::vector<double> out(counts.size(), 0.0);
    const int reach = static_cast<int>(std::ceil(3.0 * sigma_bins));
    for (int i = 0; i < n; ++i)
        for (int d = -reach; d <= reach; ++d) {
            int j = i + d;
            if (circular)
                j = ((j % n) + n) % n;
            else if (j < 0 || j >= n)
                continue;
            const double w =
                sigma_bins > 0 ? std::exp(-0.5 * d * d / (sigma_bins * sigma_bins)) : 1.0;
            out[static_cast<std::size_t>(i)] += w * counts[static_cast<std::size_t>(j)];
        }
    double sum = 0.0;
    for (const double v : out) sum += v;
    if (sum > 0.0)
        for (double& v : out) v /= sum;
    return out;
}

cv::Mat hs_joint_histogram(const cv::Mat& hsv, int hue_bins, int sat_bins) {
    if (hsv.type() != CV_8UC3)
        throw std::invalid_argument("hs_joint_histogram: hsv must be CV_8UC3");
    check_bins(hue_bins, sat_bins);
    cv::Mat hist(hue_bins, sat_bins, CV_32F, cv::Scalar(0));
    for (int v = 0; v < hsv.rows; ++v) {
        const auto* px = hsv.ptr<cv::Vec3b>(v);
        for (int u = 0; u < hsv.cols; ++u)
            hist.at<float>(hue_bin(std::min<int>(px[u][0], 179), hue_bins),
                           sat_bin(px[u][1], sat_bins)) += 1.0f;
    }
    return hist;
}

// Patch features (features::Feature HsRed..HsGrey). Maier et al. IV-B.2 classify by hue and
// saturation histograms, "to be less sensitive to illumination changes". What they leave open for a
// patch feature: the bins, and the hue of a pixel without colour (undefined at saturation 0 and
// mostly noise near it). We choose a joint hue-saturation histogram of two saturation levels, whose
// low level is one grey bin (its hue carries no information) and whose high level has six hue bins
// centred on red, yellow, green, cyan, blue and magenta (OpenCV hue 0, 30, ..., 150). Each pixel
// adds weight S to the hue bins, split linearly between the two centres nearest its hue (the paper
// smooths its bins with a Gaussian; linear soft binning is that smoothing at the scale of a bin,
// and keeps the feature continuous in hue), and 255 - S to the grey bin: the seven weights sum to
// 255 exactly, so a patch's bin means / 255 sum to 1. H and S do not change when R, G and B are
// scaled together, so neither do the bins (up to the 8-bit rounding of the HSV conversion). Writes
// the seven weights of n pixels of 8-bit HSV into planes[0..6].
void hs_histogram_weights(const std::uint8_t* hsv, int n, std::uint8_t* const* planes) {
    constexpr int kBinWidth = 180 / kHsHueBins;  // 30 hue steps between centres
    for (int c = 0; c < n; ++c) {
        const int h = std::min<int>(hsv[3 * c], 179), sat = hsv[3 * c + 1];
        const int k0 = h / kBinWidth, t = h - k0 * kBinWidth;
        const int k1 = (k0 + 1) % kHsHueBins;
        const int upper = (sat * t + kBinWidth / 2) / kBinWidth;  // rounded share of k1
        for (int k = 0; k < kHsHueBins; ++k) planes[k][c] = 0;
        planes[k0][c] = static_cast<std::uint8_t>(sat - upper);
        planes[k1][c] = static_cast<std::uint8_t>(planes[k1][c] + upper);
        planes[kHsHueBins][c] = static_cast<std::uint8_t>(255 - sat);
    }
}

}  // namespace monoscan::features
