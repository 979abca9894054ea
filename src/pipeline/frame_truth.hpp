#pragma once
// What a frame's labels say, assembled from what a dataset holds for it: the per-column truth
// (its truth CSV) and the traversability mask. Evaluation and training read the truth only
// through this, so both treat a frame with a mask but no truth CSV the same way.

#include <optional>

#include "core/camera_model.hpp"
#include "core/mask.hpp"
#include "pipeline/evaluation.hpp"

namespace monoscan::pipeline {

struct FrameTruth {
    bool known = false;  ///< false: the frame has neither truth CSV nor mask
    ColumnReference columns;
    std::optional<Mask> mask;
};

/// The truth CSV's columns when given, else the columns derived from the mask
/// (reference_from_mask, ranges within range_max_m); unknown when neither is given.
FrameTruth assemble_frame_truth(std::optional<Mask> mask, std::optional<ColumnReference> columns,
                                const CameraModel& camera, double range_max_m);

/// The top of a PixelLaserScanner's search region, the camera's horizon row (0 when the horizon
/// is above the image): where a ray without a boundary claims floor up to, and the rows
/// training calibrates its raw offset over.
int search_region_top(const CameraModel& camera);

}  // namespace monoscan::pipeline
