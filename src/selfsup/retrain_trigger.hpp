#pragma once
// The retraining trigger of Maier et al. IV-D: the correlation between the colour histogram of
// the whole current image and the one at the last training; below 0.5 the scene's appearance
// has changed and the classifiers are relabelled from the next range scan and retrained.
// The histogram is the joint hue-saturation one (the colour space the classifier uses).
// A black (or nearly black) frame has no usable hue: it is reported as blind and never
// triggers retraining.

#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace monoscan::selfsup {

struct RetrainConfig {
    double min_correlation = 0.5;  ///< paper: retrain below 0.5
    int hue_bins = 30;
    int sat_bins = 32;
    int dark_value = 16;              ///< pixels with HSV value below this are dark
    double max_dark_fraction = 0.95;  ///< more dark pixels than this: a blind frame
    void validate() const;            ///< throws std::invalid_argument naming the field
};

enum class TriggerState { kNoReference, kSimilar, kChanged, kBlind };

struct TriggerDecision {
    TriggerState state = TriggerState::kNoReference;
    double correlation = 0.0;  ///< against the reference (NaN without one, or blind)
    std::string reason;
    bool retrain() const {
        return state == TriggerState::kChanged || state == TriggerState::kNoReference;
    }
};

class RetrainTrigger {
  public:
    explicit RetrainTrigger(RetrainConfig cfg = {});
    /// Compares a CV_8UC3 BGR frame with the reference.
    TriggerDecision check(const cv::Mat& bgr) const;
    /// Makes this frame the reference (call after training on it).
    void set_reference(const cv::Mat& bgr);
    bool has_reference() const { return !reference_.empty(); }

  private:
    RetrainConfig cfg_;
    cv::Mat reference_;
};

/// True when more than max_dark_fraction of a BGR frame's pixels are darker than dark_value.
bool is_blind_frame(const cv::Mat& bgr, const RetrainConfig& cfg);

}  // namespace monoscan::selfsup
