#pragma once
// The empirical row-to-range model of PixelLaser 2.5: D = m / (row - horizon) + b, fitted to
// (image row, measured floor distance) pairs, for cameras whose mounting is not known; and the
// first-order range uncertainty of a floor pixel for a known camera (Visual SLAM with cheap
// cameras 3: range resolution falls with the square of distance).

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/camera_model.hpp"

namespace monoscan::camera {

struct RowRangeFit {
    bool ok = false;
    std::string reason;        ///< why the fit failed (empty when ok)
    double m = 0.0;            ///< metres * pixels
    double horizon_row = 0.0;  ///< image row of the horizon (pixels); rows below it see floor
    double b = 0.0;            ///< metres
    std::vector<double> residuals_m;  ///< fitted minus measured distance, per input pair
    double rms_m = 0.0;               ///< rms of residuals_m
};

/// Fits D = m / (row - horizon) + b to (row, distance) pairs by Gauss-Newton on the distance
/// residuals, started from a linearised solve. Needs at least 3 pairs with finite values,
/// positive distances, and rows that span at least 2 pixels; otherwise (and when the data
/// do not fit a floor, e.g. distances growing downward) returns ok = false with a reason.
RowRangeFit fit_row_range(const std::vector<std::pair<double, double>>& row_distance);

/// Distance for an image row under the fit; +inf at or above the horizon row (no floor there).
/// Throws std::invalid_argument when the fit is not ok.
double range_from_row(const RowRangeFit& fit, double row);

/// Horizontal distance (metres) from the point on the floor below the camera to the floor point
/// seen at `pixel`; +inf when the pixel is at or above the horizon.
double floor_range(const CameraModel& camera, const Eigen::Vector2d& pixel);

/// First-order standard deviation (metres) of floor_range() when the pixel's row is uncertain
/// with standard deviation sigma_px (the boundary error is along the column): |dD/dv| * sigma_px.
/// +inf at or above the horizon. Throws std::invalid_argument when sigma_px < 0.
double range_sigma_for_pixel_error(const CameraModel& camera, const Eigen::Vector2d& pixel,
                                   double sigma_px);

}  // namespace monoscan::camera
