#pragma once
// Reflect-101 border indexing (OpenCV's BORDER_REFLECT_101, the default of its filters: ...
// 2 1 | 0 1 2 ... n-1 | n-2 ...), for the module's filters that must give OpenCV's values at
// the image border. Inline, as cv::borderInterpolate is not, for the few per-row border pixels.

namespace monoscan::features {

/// Index in [0, n) that reflect-101 gives index i (i within n - 1 of the range, n >= 2).
inline int reflect101(int i, int n) {
    if (i < 0) return -i;
    if (i >= n) return 2 * n - 2 - i;
    return i;
}

}  // namespace monoscan::features
