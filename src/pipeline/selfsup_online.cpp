#include "pipeline/selfsup_online.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include "pipeline/selfsup_scanner.hpp"

namespace monoscan::pipeline {

void SelfSupConfig::validate() const {
    classifier.validate();
    retrain.validate();
    scan.validate();
    if (retry_frames < 1) throw std::invalid_argument("retry_frames must be >= 1");
}

SelfSupRunner::SelfSupRunner(SelfSupConfig cfg, const CameraModel& camera)
    : cfg_((cfg.validate(), std::move(cfg))),
      camera_(camera),
      layout_(scan::beam_columns(camera, 0, 16)),
      model_(cfg_.classifier),
      trigger_(cfg_.retrain) {}

cv::Mat probability_from_mask(const Mask& mask) {
    cv::Mat p(mask.height, mask.width, CV_32F);
    for (int v = 0; v < mask.height; ++v)
        for (int u = 0; u < mask.width; ++u) {
            const std::uint8_t l = mask.at(v, u);
            p.at<float>(v, u) = l == Mask::kTraversable ? 1.0f
                                : l == Mask::kObstacle  ? 0.0f
                                                        : std::numeric_limits<float>::quiet_NaN();
        }
    return p;
}

SelfSupFrame SelfSupRunner::step(int frame, const cv::Mat& bgr, double stamp,
                                 const LabelSource& labels) {
    if (bgr.type() != CV_8UC3 || bgr.cols != camera_.width || bgr.rows != camera_.height)
        throw std::invalid_argument("selfsup: the frame must be CV_8UC3 of the camera's size");
    SelfSupFrame f;
    const selfsup::TriggerDecision d = trigger_.check(bgr);
    f.correlation = d.correlation;
    std::optional<selfsup::ImageLabels> range;
    if (d.state == selfsup::TriggerState::kBlind) {
        f.mode = FrameMode::kBlind;
        f.event = d.reason;
    } else {
        // Maier et al. IV-D: (re)train when there is no model yet or the appearance changed;
        // while the floor could not be learned, try again every retry_frames frames.
        const bool retry =
            !learned_ && (last_attempt_ < 0 || frame - last_attempt_ >= cfg_.retry_frames);
        const bool changed =
            learned_ && cfg_.retrain_on_change && d.state == selfsup::TriggerState::kChanged;
        if (retry || changed) {
            last_attempt_ = frame;
            f.trained_here = true;
            f.event = changed ? d.reason : (learned_ ? "" : "first training");
            range = labels(frame);
            if (!range) {
                f.event += "; no range data for this frame";
            } else if (!range->ground.ok()) {
                f.event += "; no ground plane: " + range->ground.reason;
            } else {
                f.train = model_.train(bgr, range->mask);
                if (!f.train->status.ok) {
                    f.event += "; cannot train: " + f.train->status.reason;
                } else {
                    f.model_updated = true;
                    learned_ = f.train->learnable;
                    trigger_.set_reference(bgr);
                    if (!learned_)
                        f.event += "; this floor cannot be learned (training-frame error " +
                                   std::to_string(f.train->training_error) + "): range sensor only";
                }
            }
        }
        f.mode = learned_ ? FrameMode::kCamera : FrameMode::kRangeOnly;
    }
    if (f.mode == FrameMode::kCamera) {
        model_.classify_all(bgr, f.images);
        f.probability = f.images.relaxed;
    } else if (f.mode == FrameMode::kRangeOnly) {
        // The camera's opinion is still computed when a model exists (for scoring it), but
        // the range sensor decides.
        if (model_.trained()) model_.classify_all(bgr, f.images);
        if (!range) range = labels(frame);
        f.probability = range && range->ground.ok()
                            ? probability_from_mask(range->mask)
                            : cv::Mat(bgr.size(), CV_32F, std::numeric_limits<float>::quiet_NaN());
    } else {
        f.probability = cv::Mat(bgr.size(), CV_32F, std::numeric_limits<float>::quiet_NaN());
    }
    to_scan(f, stamp);
    return f;
}

void SelfSupRunner::to_scan(SelfSupFrame& f, double stamp) const {
    SelfSupScan s = scan_from_probability(f.probability, layout_, camera_, cfg_.scan, stamp);
    f.scan = std::move(s.scan);
    f.columns = std::move(s.columns);
    f.rows = std::move(s.rows);
}

}  // namespace monoscan::pipeline
