#pragma once
// How well a localizer tracked a reference trajectory, as `monoscan localize` reports it: the
// mean position and |heading| errors after the first `skip` steps (the filter's start-up is not
// its tracking), and the first step at which the filter called itself converged while within
// converged_error_m of the truth.

#include <limits>

#include "core/pose2.hpp"

namespace monoscan::localization {

struct TrackingScoreConfig {
    int skip = 20;                   ///< steps left out of the means at the start
    double converged_error_m = 0.2;  ///< converged_at needs the estimate this close to the truth
    void validate() const;           ///< throws std::invalid_argument naming the field
};

struct TrackingScoreResult {
    double mean_position_m = std::numeric_limits<double>::quiet_NaN();  ///< NaN: none counted
    double mean_heading_rad = std::numeric_limits<double>::quiet_NaN();
    int counted = 0;        ///< steps in the means
    int converged_at = -1;  ///< first converged step near the truth, -1 = never
};

class TrackingScore {
  public:
    explicit TrackingScore(const TrackingScoreConfig& config = {});
    /// One step with a reference pose. Steps may skip (steps without a reference are simply
    /// not added); throws std::invalid_argument for a non-finite pose.
    void add(int step, const Pose2& estimate, const Pose2& reference, bool converged);
    TrackingScoreResult result() const;

  private:
    TrackingScoreConfig config_;
    double position_sum_ = 0.0, heading_sum_ = 0.0;
    int counted_ = 0, converged_at_ = -1;
};

}  // namespace monoscan::localization
