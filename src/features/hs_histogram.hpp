#pragma once
// Hue and saturation histograms (Maier et al. IV-B.2 and IV-D) of an HSV image (OpenCV's
// 8-bit HSV: hue 0..179, saturation 0..255), over all pixels or those a selection marks.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace monoscan::features {

struct HsHistogram {
    std::vector<double> hue;         ///< counts per hue bin (0..179 split evenly)
    std::vector<double> saturation;  ///< counts per saturation bin (0..255 split evenly)
    double pixels = 0.0;             ///< pixels counted
};

/// Hue and saturation counts of the pixels of `hsv` (CV_8UC3) where `select` (CV_8UC1 of the
/// same size, or empty = all) is non-zero. Throws std::invalid_argument on wrong types, sizes or
/// bin counts (each in [2, 256]).
HsHistogram hs_histogram(const cv::Mat& hsv, const cv::Mat& select, int hue_bins, int sat_bins);

/// Bin of an 8-bit hue (0..179) or saturation (0..255) value.
inline int hue_bin(int hue, int bins) { return hue * bins / 180; }
inline int sat_bin(int sat, int bins) { return sat * bins / 256; }

/// Smooths counts with a Gaussian of sigma_bins (circularly when `circular`, as hue is) and
/// normalises them to sum 1 (all zeros stay zeros). sigma 0: no smoothing.
std::vector<double> smooth_normalise(const std::vector<double>& counts, double sigma_bins,
                                     bool circular);

/// The joint hue-saturation histogram of the whole image (CV_32FC1, hue_bins x sat_bins), for
/// comparing frames with cv::compareHist.
cv::Mat hs_joint_histogram(const cv::Mat& hsv, int hue_bins, int sat_bins);

/// The weights of the patch features' hue-saturation histogram (features::Feature HsRed ..
/// HsGrey; hs_histogram.cpp says how they are chosen) of n pixels of 8-bit HSV (3 bytes each):
/// planes[k][c] for bin k in [0, 7) and pixel c; the seven weights of a pixel sum to 255.
void hs_histogram_weights(const std::uint8_t* hsv, int n, std::uint8_t* const* planes);

}  // namespace monoscan::features
