#pragma once
// A dataset frame's labels as evaluation and training use them (pipeline::FrameTruth): its
// truth CSV and mask read with io/frame_data's checks, then assembled by the pipeline.

#include <vector>

#include "io/dataset.hpp"
#include "pipeline/frame_truth.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::io {

/// The frame's truth CSV and mask (either may be absent), assembled with ranges within the
/// dataset's range_max_m.
pipeline::FrameTruth load_frame_labels(const Dataset& dataset, const FrameRecord& frame);

/// Frames [first, last) as training frames (image + true boundary, searched below the camera's
/// horizon). Throws monoscan::Error naming frames.csv and the frame's line when a frame has no
/// labels. Shows a progress bar unless quiet.
std::vector<pipeline::LabelledFrame> load_labelled_frames(const Dataset& dataset, int first,
                                                          int last, bool quiet);

}  // namespace monoscan::io
