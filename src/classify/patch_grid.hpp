#pragma once
// The grid of overlapping square patches the texture classifier and relaxation labelling work
// on (Maier et al. IV-B.3, IV-C): patches of size `patch_px` every `stride_px` pixels, row-major
// by top-left corner, as features::dct_feature_grid lays them out.

#include <opencv2/core.hpp>

#include "core/mask.hpp"

namespace monoscan::classify {

struct PatchGrid {
    int patch_px = 16;
    int stride_px = 8;
    int nx = 0, ny = 0;         ///< patches per row and per column
    int width = 0, height = 0;  ///< image size

    /// The grid over a width x height image. Throws std::invalid_argument when no patch fits.
    static PatchGrid over(int width, int height, int patch_px = 16, int stride_px = 8);
    int count() const { return nx * ny; }
};

/// Per patch (CV_8SC1, ny x nx): 1 traversable, 0 obstacle, -1 not a training example. A patch
/// takes a class when more than `class_fraction` of its labelled pixels share it and at least
/// `min_labelled_fraction` of its pixels are labelled (Maier et al. IV-B.3, theta_P = 90 %).
cv::Mat patch_labels(const Mask& mask, const PatchGrid& grid, double class_fraction = 0.9,
                     double min_labelled_fraction = 0.5);

/// Per pixel (CV_32FC1, the image's size) the mean of the values (CV_32FC1, ny x nx) of the
/// patches containing it; NaN where no patch covers a pixel.
cv::Mat patch_mean_per_pixel(const cv::Mat& patch_values, const PatchGrid& grid);

/// Per pixel (CV_32FC1, the image's size) the values of the patches interpolated bilinearly
/// between the patches' centres (constant beyond the outermost centres). NaN patches make the
/// pixels they touch NaN.
cv::Mat patch_bilinear_per_pixel(const cv::Mat& patch_values, const PatchGrid& grid);

/// Per patch the mean of a per-pixel CV_32FC1 image over the patch (NaN pixels skipped; NaN
/// when all are).
cv::Mat pixel_mean_per_patch(const cv::Mat& pixels, const PatchGrid& grid);

}  // namespace monoscan::classify
