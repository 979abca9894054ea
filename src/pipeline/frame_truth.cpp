#include "pipeline/frame_truth.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "scan/boundary_to_scan.hpp"

namespace monoscan::pipeline {

FrameTruth assemble_frame_truth(std::optional<Mask> mask, std::optional<ColumnReference> columns,
                                const CameraModel& camera, double range_max_m) {
    FrameTruth t;
    t.mask = std::move(mask);
    if (columns) {
        t.columns = std::move(*columns);
        t.known = true;
    } else if (t.mask) {
        t.columns = reference_from_mask(*t.mask, camera, range_max_m);
        t.known = true;
    }
    return t;
}

int search_region_top(const CameraModel& camera) {
    try {
        return std::max(0, scan::beam_columns(camera, 0, 0).horizon_row);
    } catch (const std::invalid_argument&) {
        return 0;  // no horizon in the image: the search runs to the top row
    }
}

}  // namespace monoscan::pipeline
