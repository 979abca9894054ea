#include "localization/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace monoscan::localization {

TrajectoryError absolute_trajectory_error(const std::vector<Pose2>& estimate,
                                          const std::vector<Pose2>& reference) {
    if (estimate.size() != reference.size())
        throw std::invalid_argument("absolute_trajectory_error: the trajectories differ in size");
    if (estimate.empty()) throw std::invalid_argument("absolute_trajectory_error: no poses");
    const auto n = static_cast<double>(estimate.size());
    double ex = 0, ey = 0, rx = 0, ry = 0;
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        if (!std::isfinite(estimate[i].x) || !std::isfinite(estimate[i].y) ||
            !std::isfinite(reference[i].x) || !std::isfinite(reference[i].y))
            throw std::invalid_argument("absolute_trajectory_error: a pose is not finite");
        ex += estimate[i].x, ey += estimate[i].y, rx += reference[i].x, ry += reference[i].y;
    }
    ex /= n, ey /= n, rx /= n, ry /= n;
    // The rotation maximising sum r_i . R e_i (centred): theta = atan2(sum cross, sum dot).
    double dot = 0, cross = 0;
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        const double ax = estimate[i].x - ex, ay = estimate[i].y - ey;
        const double bx = reference[i].x - rx, by = reference[i].y - ry;
        dot += ax * bx + ay * by;
        cross += ax * by - ay * bx;
    }
    const double theta = (dot == 0 && cross == 0) ? 0.0 : std::atan2(cross, dot);
    const double c = std::cos(theta), s = std::sin(theta);
    TrajectoryError r;
    r.T_reference_estimate = Pose2(rx - (c * ex - s * ey), ry - (s * ex + c * ey), theta);
    double sum2 = 0;
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        const Eigen::Vector2d p =
            r.T_reference_estimate * Eigen::Vector2d(estimate[i].x, estimate[i].y);
        const double d = std::hypot(p.x() - reference[i].x, p.y() - reference[i].y);
        sum2 += d * d;
        r.max_m = std::max(r.max_m, d);
    }
    r.rmse_m = std::sqrt(sum2 / n);
    r.count = estimate.size();
    return r;
}

}  // namespace monoscan::localization
