#include "core/range_scan.hpp"

#include <cmath>
#include <stdexcept>

namespace monoscan {

double RangeScan::angle_max() const {
    return ranges.empty() ? angle_min : angle(ranges.size() - 1);
}

bool RangeScan::is_hit(std::size_t i) const {
    const float r = ranges[i];
    return std::isfinite(r) && r >= range_min && r <= range_max;
}

bool RangeScan::is_free(std::size_t i) const { return std::isinf(ranges[i]) && ranges[i] > 0; }

void RangeScan::validate() const {
    if (!sigmas.empty() && sigmas.size() != ranges.size())
        throw std::invalid_argument("RangeScan: sigmas has " + std::to_string(sigmas.size()) +
                                    " entries but ranges has " + std::to_string(ranges.size()));
    if (!(range_min >= 0.0) || !(range_max > range_min))
        throw std::invalid_argument("RangeScan: need 0 <= range_min < range_max");
    if (ranges.size() > 1 && !(angle_increment != 0.0))
        throw std::invalid_argument("RangeScan: angle_increment must be non-zero");
}

}  // namespace monoscan
