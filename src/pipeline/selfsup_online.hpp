#pragma once
// The online self-supervised loop of Maier et al. (Fig. 2, IV-D, V-D) as a robot runs it:
// train the fused classifier from the first range scan's labels, classify every frame into the
// traversability image I_p, turn I_p into a boundary per column and a RangeScan, and retrain
// from the next range scan when the colour-histogram correlation falls below 0.5. When the labels
// cannot train a model (no ground plane, a class missing, the SVM failing) or the training frame
// itself is classified badly ("this floor cannot be learned", V-D), the runner falls back to
// the range sensor alone: I_p is the range labels of the frame, and it tries to learn again
// every retry_frames frames.
//
// Range labels come from a callback, so that reading sweeps or depth images stays outside.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "classify/fusion.hpp"
#include "core/camera_model.hpp"
#include "core/mask.hpp"
#include "core/range_scan.hpp"
#include "scan/boundary_to_scan.hpp"
#include "selfsup/image_labels.hpp"
#include "selfsup/retrain_trigger.hpp"

namespace monoscan::pipeline {

struct SelfSupConfig {
    classify::FusedConfig classifier;
    selfsup::RetrainConfig retrain;
    scan::ScanConfig scan;
    int retry_frames = 10;          ///< while range-only, try to learn again after this many frames
    bool retrain_on_change = true;  ///< false: train once (the protocol of Table I's scoring)
    void validate() const;          ///< throws std::invalid_argument naming the field
};

/// The range sensor's labels of frame i, or nullopt when it has none for that frame.
using LabelSource = std::function<std::optional<selfsup::ImageLabels>(int frame)>;

enum class FrameMode { kCamera, kRangeOnly, kBlind };

struct SelfSupFrame {
    FrameMode mode = FrameMode::kRangeOnly;
    bool trained_here = false;   ///< a training was attempted on this frame
    bool model_updated = false;  ///< ... and it replaced the model
    std::string event;           ///< why it trained, fell back or skipped (empty: nothing new)
    double correlation = 0.0;    ///< histogram correlation with the last training (NaN: none)
    std::optional<classify::FusedTrainReport> train;
    classify::FusedOutput images;  ///< all stages (empty while there is no model)
    cv::Mat probability;           ///< I_p, CV_32FC1; NaN = unknown
    std::vector<int> columns;      ///< image column per beam
    std::vector<float> rows;       ///< boundary row per beam (NaN: none)
    RangeScan scan;
};

class SelfSupRunner {
  public:
    /// Throws std::invalid_argument on a bad config or a camera that sees no floor.
    SelfSupRunner(SelfSupConfig cfg, const CameraModel& camera);
    /// Processes one CV_8UC3 BGR frame of the camera's size.
    SelfSupFrame step(int frame, const cv::Mat& bgr, double stamp, const LabelSource& labels);
    bool learned() const { return learned_; }

  private:
    void to_scan(SelfSupFrame& f, double stamp) const;
    SelfSupConfig cfg_;
    CameraModel camera_;
    scan::BeamLayout layout_;
    classify::FusedClassifier model_;
    selfsup::RetrainTrigger trigger_;
    bool learned_ = false;  ///< the model is trained and passed the training-frame check
    int last_attempt_ = -1;
};

/// I_p of range labels: 1 traversable, 0 obstacle, NaN unknown.
cv::Mat probability_from_mask(const Mask& mask);

}  // namespace monoscan::pipeline
