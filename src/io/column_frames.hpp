#pragma once
// A dataset's frames as column images for the learned range functions (scan/gp_range.hpp):
// the panorama of an omnidirectional dataset (dataset.yaml's `omni` block) or the frame of a
// perspective one, with the per-column ground truth (boundary row and floor range: the laser
// end point's row and range, from the simulator or from depth).

#include <optional>
#include <vector>

#include "camera/omni.hpp"
#include "io/dataset.hpp"
#include "scan/gp_range.hpp"

namespace monoscan::io {

struct ColumnFrame {
    scan::ColumnImage image;
    ColumnTruth truth;  ///< one entry per column of the column image; empty when none
    int frame_width = 0, frame_height = 0;
};

class ColumnFrameSource {
  public:
    explicit ColumnFrameSource(const Dataset& dataset);
    /// Reads frame i (0-based index into the table). With need_truth, a frame without a truth
    /// CSV throws monoscan::Error naming the dataset.
    ColumnFrame load(int i, const camera::BrightnessConfig& lmd, bool need_truth) const;
    scan::ColumnImageKind kind() const;
    /// Beams: every `step`-th panorama column, or `step`-th perspective column at uniform
    /// bearings (scan::beam_columns with width / step beams).
    scan::BeamColumns beams(int step) const;

  private:
    const Dataset& dataset_;
    std::optional<camera::OmniUnwarper> unwarp_;
};

}  // namespace monoscan::io
