#include "localization/tracking_score.hpp"

#include <cmath>
#include <stdexcept>

namespace monoscan::localization {

void TrackingScoreConfig::validate() const {
    if (skip < 0) throw std::invalid_argument("TrackingScoreConfig.skip must be >= 0");
    if (!(converged_error_m > 0) || !std::isfinite(converged_error_m))
        throw std::invalid_argument("TrackingScoreConfig.converged_error_m must be > 0");
}

TrackingScore::TrackingScore(const TrackingScoreConfig& config) : config_(config) {
    config_.validate();
}

void TrackingScore::add(int step, const Pose2& estimate, const Pose2& reference, bool converged) {
    for (const double v :
         {estimate.x, estimate.y, estimate.theta, reference.x, reference.y, reference.theta})
        if (!std::isfinite(v)) throw std::invalid_argument("TrackingScore: a pose is not finite");
    const double e = std::hypot(estimate.x - reference.x, estimate.y - reference.y);
    if (converged_at_ < 0 && converged && e < config_.converged_error_m) converged_at_ = step;
    if (step < config_.skip) return;
    position_sum_ += e;
    heading_sum_ += std::abs(normalize_angle(estimate.theta - reference.theta));
    ++counted_;
}

TrackingScoreResult TrackingScore::result() const {
    TrackingScoreResult r;
    r.counted = counted_;
    r.converged_at = converged_at_;
    if (counted_ > 0) {
        r.mean_position_m = position_sum_ / counted_;
        r.mean_heading_rad = heading_sum_ / counted_;
    }
    return r;
}

}  // namespace monoscan::localization
