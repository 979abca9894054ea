#pragma once
// The DCT texture vector of Maier et al. IV-B.3: the 2-D DCT D of a 16x16 hue patch, split into
// regions C_0..C_12; f_DCT = (M_0, M_1, M_2, M_3, V_4, ..., V_12), the means of the four lowest
// frequency regions and the variances of the others (eq. 4).
//
// Fig. 3's region layout is not in the text. The text fixes C_0 = D(1,1) and C_4 = {D(1,3),
// D(1,4), D(2,3), D(2,4)} (1-based). We take the dyadic layout that both fit and that the
// caption's "growing blocks" implies: blocks doubling in size, each level in the zig-zag order
// right, below, diagonal (0-based rows x cols):
//   C0 (0,0)  C1 (0,1)  C2 (1,0)  C3 (1,1)                    1x1
//   C4 r0-1 c2-3   C5 r2-3 c0-1   C6 r2-3 c2-3                2x2
//   C7 r0-3 c4-7   C8 r4-7 c0-3   C9 r4-7 c4-7                4x4
//   C10 r0-7 c8-15 C11 r8-15 c0-7 C12 r8-15 c8-15             8x8
// This gives 13 values; the paper writes p_T: R^12, one fewer than its own eq. (4) lists (we
// keep all thirteen terms of eq. 4).

#include <array>

#include <opencv2/core.hpp>

namespace monoscan::features {

inline constexpr int kDctPatchSize = 16;
inline constexpr int kDctFeatureCount = 13;
using DctFeatures = std::array<float, kDctFeatureCount>;

/// f_DCT of a 16x16 CV_32FC1 patch (the hue channel's values).
DctFeatures dct_features(const cv::Mat& patch);

/// f_DCT of every 16x16 patch of a CV_8UC1 hue image at `stride_px` steps, patches in row-major
/// order of their top-left corners (0, stride, 2 stride, ... while the patch fits): a CV_32FC1
/// matrix with one row per patch and kDctFeatureCount columns. Throws std::invalid_argument on
/// a wrong type or an image smaller than one patch.
cv::Mat dct_feature_grid(const cv::Mat& hue, int stride_px = 8);

/// The region index (0..12) of DCT coefficient (row, col) of a 16x16 patch.
int dct_region(int row, int col);

}  // namespace monoscan::features
