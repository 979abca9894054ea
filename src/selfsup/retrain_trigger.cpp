#include "selfsup/retrain_trigger.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "features/hs_histogram.hpp"

namespace monoscan::selfsup {

void RetrainConfig::validate() const {
    if (!(min_correlation > -1.0 && min_correlation < 1.0))
        throw std::invalid_argument("min_correlation must be in (-1, 1)");
    if (hue_bins < 2 || hue_bins > 180) throw std::invalid_argument("hue_bins must be in [2, 180]");
    if (sat_bins < 2 || sat_bins > 256) throw std::invalid_argument("sat_bins must be in [2, 256]");
    if (dark_value < 0 || dark_value > 255)
        throw std::invalid_argument("dark_value must be in [0, 255]");
    if (!(max_dark_fraction > 0.0 && max_dark_fraction <= 1.0))
        throw std::invalid_argument("max_dark_fraction must be in (0, 1]");
}

RetrainTrigger::RetrainTrigger(RetrainConfig cfg) : cfg_(cfg) { cfg_.validate(); }

namespace {
cv::Mat histogram_of(const cv::Mat& bgr, const RetrainConfig& cfg) {
    if (bgr.type() != CV_8UC3 || bgr.empty())
        throw std::invalid_argument("retrain trigger: the frame must be CV_8UC3 BGR");
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    return features::hs_joint_histogram(hsv, cfg.hue_bins, cfg.sat_bins);
}
}  // namespace

bool is_blind_frame(const cv::Mat& bgr, const RetrainConfig& cfg) {
    if (bgr.type() != CV_8UC3 || bgr.empty())
        throw std::invalid_argument("retrain trigger: the frame must be CV_8UC3 BGR");
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    const double dark = cv::countNonZero(grey < cfg.dark_value);
    return dark > cfg.max_dark_fraction * static_cast<double>(grey.total());
}

TriggerDecision RetrainTrigger::check(const cv::Mat& bgr) const {
    TriggerDecision d;
    d.correlation = std::numeric_limits<double>::quiet_NaN();
    if (is_blind_frame(bgr, cfg_)) {
        d.state = TriggerState::kBlind;
        d.reason = "the frame is black: no colour histogram to compare";
        return d;
    }
    if (reference_.empty()) {
        d.state = TriggerState::kNoReference;
        d.reason = "no training yet";
        return d;
    }
    // Maier et al. IV-D: histogram correlation with the last training's histogram.
    d.correlation = cv::compareHist(histogram_of(bgr, cfg_), reference_, cv::HISTCMP_CORREL);
    if (d.correlation < cfg_.min_correlation) {
        d.state = TriggerState::kChanged;
        d.reason = "histogram correlation " + std::to_string(d.correlation) + " < " +
                   std::to_string(cfg_.min_correlation);
    } else {
        d.state = TriggerState::kSimilar;
    }
    return d;
}

void RetrainTrigger::set_reference(const cv::Mat& bgr) { reference_ = histogram_of(bgr, cfg_); }

}  // namespace monoscan::selfsup
