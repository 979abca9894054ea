#pragma once
// Absolute trajectory error (Sturm et al. 2012, the TUM RGB-D benchmark's ATE, in 2-D): the
// estimated positions are aligned to the reference ones by the rigid transform (rotation and
// translation, no scale) that minimises the squared distances (Umeyama 1991 / Horn 1987 in
// closed form), and the error is the RMSE of the remaining distances. Poses are paired by
// index; headings do not enter.

#include <cstddef>
#include <vector>

#include "core/pose2.hpp"

namespace monoscan::localization {

struct TrajectoryError {
    double rmse_m = 0.0;         ///< ATE RMSE after the alignment
    double max_m = 0.0;          ///< largest remaining distance
    Pose2 T_reference_estimate;  ///< the alignment applied to the estimate
    std::size_t count = 0;
};

/// Throws std::invalid_argument when the sizes differ, a pose is not finite, or both are empty.
TrajectoryError absolute_trajectory_error(const std::vector<Pose2>& estimate,
                                          const std::vector<Pose2>& reference);

}  // namespace monoscan::localization
