#include "camera/range_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

#include "camera/floor_projection.hpp"
#include "core/units.hpp"

namespace monoscan::camera {
namespace {

RowRangeFit failed(std::string reason) {
    RowRangeFit fit;
    fit.reason = std::move(reason);
    return fit;
}

// Sum of squared distance residuals of D = m / (row - h) + b; +inf when a row is at or above
// the horizon (the model has no floor there).
double cost(const std::vector<std::pair<double, double>>& pairs, const Eigen::Vector3d& mhb) {
    double sum = 0.0;
    for (const auto& [row, distance] : pairs) {
        const double denom = row - mhb[1];
        if (denom <= 1e-9) return kInf;
        const double r = mhb[0] / denom + mhb[2] - distance;
        sum += r * r;
    }
    return sum;
}

}  // namespace

RowRangeFit fit_row_range(const std::vector<std::pair<double, double>>& row_distance) {
    const auto n = static_cast<Eigen::Index>(row_distance.size());
    if (n < 3) return failed("need at least 3 (row, distance) pairs, got " + std::to_string(n));
    double row_min = kInf, row_max = -kInf;
    for (const auto& [row, distance] : row_distance) {
        if (!std::isfinite(row) || !std::isfinite(distance))
            return failed("rows and distances must be finite numbers");
        if (distance <= 0.0) return failed("distances must be positive");
        row_min = std::min(row_min, row);
        row_max = std::max(row_max, row);
    }
    if (row_max - row_min < 2.0)
        return failed("degenerate pairs: all rows lie within 2 pixels of each other");

    // PixelLaser 2.5: D = m / (row - horizon) + b. Multiplying out gives a problem linear in
    // (c, horizon, b) with c = m - b * horizon: D * row = c + horizon * D + b * row.
    Eigen::MatrixXd A(n, 3);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto [row, distance] = row_distance[static_cast<std::size_t>(i)];
        A.row(i) << 1.0, distance, row;
        y[i] = distance * row;
    }
    const Eigen::Vector3d chb = A.colPivHouseholderQr().solve(y);
    Eigen::Vector3d x(chb[0] + chb[2] * chb[1], chb[1], chb[2]);  // (m, horizon, b)
    if (!x.allFinite() || cost(row_distance, x) == kInf) {
        // The linearised solve can put the horizon among the rows for noisy data: start from a
        // pure 1/(row - h) model with the horizon just above the highest (smallest) row instead.
        x = Eigen::Vector3d(1.0, row_min - 0.5 * (row_max - row_min), 0.0);
        double s_xx = 0, s_xy = 0, s_x = 0, s_y = 0;
        for (const auto& [row, distance] : row_distance) {
            const double u = 1.0 / (row - x[1]);
            s_xx += u * u, s_xy += u * distance, s_x += u, s_y += distance;
        }
        const double nd = static_cast<double>(n);
        x[0] = (nd * s_xy - s_x * s_y) / (nd * s_xx - s_x * s_x);
        x[2] = (s_y - x[0] * s_x) / nd;
    }

    // Levenberg-Marquardt on the distance residuals (the linearised solve weights far points
    // by their distance; the measurement error is in the distance).
    double current = cost(row_distance, x);
    double lambda = 1e-3;
    bool converged = false;
    for (int it = 0; it < 200 && !converged && std::isfinite(current); ++it) {
        Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
        Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
        for (const auto& [row, distance] : row_distance) {
            const double inv = 1.0 / (row - x[1]);
            const Eigen::Vector3d J(inv, x[0] * inv * inv, 1.0);
            const double r = x[0] * inv + x[2] - distance;
            JtJ += J * J.transpose();
            Jtr += J * r;
        }
        bool improved = false;
        for (int tries = 0; tries < 20 && !improved; ++tries) {
            Eigen::Matrix3d H = JtJ;
            H.diagonal() *= 1.0 + lambda;
            const Eigen::Vector3d step = H.ldlt().solve(-Jtr);
            const Eigen::Vector3d next = x + step;
            const double c = step.allFinite() ? cost(row_distance, next) : kInf;
            if (c < current) {
                converged = current - c < 1e-14 * (1.0 + current);
                x = next, current = c, lambda = std::max(lambda * 0.3, 1e-12);
                improved = true;
            } else {
                lambda *= 10.0;
            }
        }
        if (!improved) break;
    }

    if (!std::isfinite(current)) return failed("the pairs do not fit D = m / (row - horizon) + b");
    if (x[0] <= 0.0)
        return failed("distances do not fall with the image row, as a floor's do (m <= 0)");
    RowRangeFit fit;
    fit.ok = true;
    fit.m = x[0], fit.horizon_row = x[1], fit.b = x[2];
    double sum = 0;
    for (const auto& [row, distance] : row_distance) {
        fit.residuals_m.push_back(range_from_row(fit, row) - distance);
        sum += fit.residuals_m.back() * fit.residuals_m.back();
    }
    fit.rms_m = std::sqrt(sum / static_cast<double>(n));
    return fit;
}

double range_from_row(const RowRangeFit& fit, double row) {
    if (!fit.ok) throw std::invalid_argument("range_from_row: the fit is not ok: " + fit.reason);
    if (row <= fit.horizon_row) return kInf;
    return fit.m / (row - fit.horizon_row) + fit.b;
}

double floor_range(const CameraModel& camera, const Eigen::Vector2d& pixel) {
    const auto floor = pixel_to_floor(camera, pixel);
    if (!floor) return kInf;
    return (*floor - Eigen::Vector2d(camera.mounting.x_m, camera.mounting.y_m)).norm();
}

double range_sigma_for_pixel_error(const CameraModel& camera, const Eigen::Vector2d& pixel,
                                   double sigma_px) {
    if (!(sigma_px >= 0.0)) throw std::invalid_argument("range_sigma: sigma_px must be >= 0");
    // First-order propagation: sigma_D = |dD/dv| * sigma_v, by a central difference small
    // enough to be the derivative (D is smooth below the horizon).
    constexpr double kStep = 1e-3;  // pixels
    const double below = floor_range(camera, pixel + Eigen::Vector2d(0, kStep));
    const double above = floor_range(camera, pixel - Eigen::Vector2d(0, kStep));
    if (!std::isfinite(below) || !std::isfinite(above)) return kInf;
    return std::abs(below - above) / (2.0 * kStep) * sigma_px;
}

}  // namespace monoscan::camera
