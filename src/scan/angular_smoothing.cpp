#include "scan/angular_smoothing.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace monoscan::scan {

void AngularSmoothingConfig::validate() const {
    if (!(length_rad > 0.0) || !std::isfinite(length_rad))
        throw std::invalid_argument("AngularSmoothingConfig.length_rad: must be > 0");
}

void smooth_scan(std::vector<double>& mean, const std::vector<double>& variance,
                 const std::vector<double>& angle_rad, const AngularSmoothingConfig& cfg) {
    cfg.validate();
    const std::size_t n = mean.size();
    if (variance.size() != n || angle_rad.size() != n)
        throw std::invalid_argument("smooth_scan: mean, variance and angles differ in size");
    if (n < 2) return;
    Eigen::Map<Eigen::VectorXd> y(mean.data(), static_cast<Eigen::Index>(n));
    if (!y.allFinite()) throw std::invalid_argument("smooth_scan: a mean is not finite");
    const double m0 = y.mean();
    const double sf2 = std::max(1e-6, (y.array() - m0).square().mean());
    const auto ni = static_cast<Eigen::Index>(n);
    Eigen::MatrixXd k(ni, ni);
    for (Eigen::Index i = 0; i < ni; ++i) {
        for (Eigen::Index j = 0; j <= i; ++j) {
            const double da =
                angle_rad[static_cast<std::size_t>(i)] - angle_rad[static_cast<std::size_t>(j)];
            // The chord 2 sin(da / 2) makes the kernel periodic (a valid kernel on the circle).
            const double d = cfg.full_circle ? 2.0 * std::sin(0.5 * da) : da;
            k(i, j) = k(j, i) = sf2 * std::exp(-0.5 * d * d / (cfg.length_rad * cfg.length_rad));
        }
    }
    Eigen::MatrixXd ky = k;
    for (Eigen::Index i = 0; i < ni; ++i) {
        const double v = variance[static_cast<std::size_t>(i)];
        if (!(v > 0.0) || !std::isfinite(v))
            throw std::invalid_argument("smooth_scan: a variance is not positive and finite");
        ky(i, i) += v;
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(ky);
    if (llt.info() != Eigen::Success) throw std::invalid_argument("smooth_scan: K not PD");
    // Posterior mean of the GP over bearing: m0 + K (K + D)^-1 (y - m0).
    const Eigen::VectorXd smoothed = (k * llt.solve((y.array() - m0).matrix())).array() + m0;
    y = smoothed;
}

}  // namespace monoscan::scan
