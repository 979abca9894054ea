#include "mapping/scan_cut.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace monoscan::mapping {

RangeScan cut_scan(const RangeScan& scan, const ScanCut& cut) {
    scan.validate();
    RangeScan out;
    out.stamp = scan.stamp;
    out.angle_increment = scan.angle_increment;
    out.range_min = scan.range_min;
    out.range_max =
        cut.max_range_m > 0.0 ? std::min(scan.range_max, cut.max_range_m) : scan.range_max;
    if (!(out.range_max > out.range_min))
        throw std::invalid_argument("cut_scan: max_range_m must exceed the scan's range_min");
    const double half_fov = 0.5 * cut.fov_rad + 1e-9;
    const bool has_sigmas = !scan.sigmas.empty();
    bool first = true;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const double a = scan.angle(i);
        if (cut.fov_rad > 0.0 && std::abs(a) > half_fov) continue;
        if (first) out.angle_min = a;
        first = false;
        float r = scan.ranges[i];
        if (scan.is_free(i) || (scan.is_hit(i) && r > out.range_max))
            r = std::numeric_limits<float>::infinity();
        else if (!scan.is_hit(i))
            r = std::numeric_limits<float>::quiet_NaN();
        out.ranges.push_back(r);
        if (has_sigmas) out.sigmas.push_back(scan.sigmas[i]);
    }
    if (out.ranges.empty())
        throw std::invalid_argument("cut_scan: no beam inside the field of view");
    return out;
}

}  // namespace monoscan::mapping
