#pragma once
// Fixtures shared by the mapping tests: a grid config with 1 m cells and a one-beam scan.

#include "core/range_scan.hpp"
#include "mapping/config.hpp"

namespace monoscan::mapping::testing {

/// A config with `resolution` m cells (1 m by default, so cell centres are at x.5) that grows
/// by one cell at a time.
inline MappingConfig unit_config(double resolution = 1.0) {
    MappingConfig c;
    c.resolution_m = resolution;
    c.growth_margin_cells = 1;
    return c;
}

/// One beam straight ahead (bearing 0) of `range`, with an optional sigma (< 0: none).
inline RangeScan one_beam(float range, float range_max, float sigma = -1.0f) {
    RangeScan s;
    s.angle_min = 0.0;
    s.angle_increment = 0.1;
    s.range_min = 0.1;
    s.range_max = range_max;
    s.ranges = {range};
    if (sigma >= 0.0f) s.sigmas = {sigma};
    return s;
}

}  // namespace monoscan::mapping::testing
