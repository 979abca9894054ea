#pragma once
// Loading one frame's files from a dataset folder, with the checks every command needs: paths
// resolved against the folder, image sizes equal to the dataset camera's, errors naming the
// file. Absent optional files (empty cells in frames.csv) give std::nullopt.

#include <optional>

#include <opencv2/core/mat.hpp>

#include "core/mask.hpp"
#include "io/dataset.hpp"

namespace monoscan::io {

/// The frame's colour image, 8-bit BGR, camera.width x camera.height.
cv::Mat load_frame_image(const Dataset& dataset, const FrameRecord& frame);
/// The frame's traversability mask (see read_mask), or nullopt when the frame has none.
std::optional<Mask> load_frame_mask(const Dataset& dataset, const FrameRecord& frame);
/// The frame's depth image (CV_16UC1, units of depth_scale_m), or nullopt.
std::optional<cv::Mat> load_frame_depth(const Dataset& dataset, const FrameRecord& frame);
/// The frame's per-column ground truth (one entry per image column), or nullopt.
/// The optional RGB-D + infrared columns (docs/dataset-format.md): the 16-bit infrared image,
/// the 8-bit material image and the fan-on depth image, each checked against the camera's size;
/// nullopt when the frame has none.
std::optional<cv::Mat> load_frame_infrared(const Dataset& dataset, const FrameRecord& frame);
std::optional<cv::Mat> load_frame_material(const Dataset& dataset, const FrameRecord& frame);
std::optional<cv::Mat> load_frame_depth_fan(const Dataset& dataset, const FrameRecord& frame);
std::optional<ColumnTruth> load_frame_truth(const Dataset& dataset, const FrameRecord& frame);

}  // namespace monoscan::io
