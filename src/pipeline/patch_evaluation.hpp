#pragma once
// Patch accuracy (PixelLaser 3.1): which patches of a frame are scored, and their true labels.
// The classifier's answers come from the scanner that scanned the frame
// (PixelLaserScanner::patch_traversable), so that its per-frame state (floor references) is
// the scan's.

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include "pipeline/evaluation.hpp"
#include "pipeline/frame_truth.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::pipeline {

/// The patches scored in frame `frame`: PixelLaser 2.1's sample around the true boundary (as
/// training samples it, with a seed of the frame's index) when the frame has a true boundary,
/// else a regular 16 x 8 grid over the image. `around_truth` says which.
std::vector<PatchSample> evaluation_patches(const FrameTruth& truth, int width, int height,
                                            int patch_size, int patches_per_group, int frame,
                                            bool& around_truth);

/// The true label of the size x size patch at top-left (x, y): by the mask (the majority of its
/// known pixels; nullopt when fewer than half are known), else by the true boundary at the
/// patch's centre column (traversable when the patch's centre lies at or below it).
std::optional<bool> true_patch_label(const FrameTruth& truth, int x, int y, int size);

/// One frame's scored patches: the sample of evaluation_patches with a known true label, each
/// classified by `scanner`, which must just have scanned this frame (its floor references).
struct FramePatchScores {
    std::vector<PatchOutcome> outcomes;
    std::vector<cv::Rect> wrong;  ///< the misclassified patches (image pixels), for overlays
};
FramePatchScores score_frame_patches(const PixelLaserScanner& scanner, const FrameTruth& truth,
                                     int width, int height, int frame);

}  // namespace monoscan::pipeline
