#pragma once
// A camera-like view of a wide scan: keep only the beams within a field of view centred on
// the sensor's forward axis and shorten the range limit. Used to ask "would the algorithms
// built for 180-degree, 80 m lasers still work with what a camera sees" (PixelLaser 3.4:
// 60-degree scans).

#include "core/range_scan.hpp"

namespace monoscan::mapping {

struct ScanCut {
    double fov_rad = 0.0;      ///< full field of view kept, centred on bearing 0; <= 0 = all
    double max_range_m = 0.0;  ///< new range_max; <= 0 = keep the scan's own
};

/// Beams with |bearing| <= fov/2 are kept (in order, with their sigmas). The new range_max is
/// min(scan.range_max, cut.max_range_m). A beam that hit something beyond the new limit, or
/// saw nothing (+inf), becomes +inf: the camera would see free floor up to its limit. Finite
/// ranges that were invalid (beyond the old range_max, below range_min) stay invalid as NaN.
/// Throws std::invalid_argument when no beam is left.
RangeScan cut_scan(const RangeScan& scan, const ScanCut& cut);

}  // namespace monoscan::mapping
