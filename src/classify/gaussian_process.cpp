#include "classify/gaussian_process.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>

namespace monoscan::classify {

namespace {

Eigen::MatrixXd squared_distances(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
    const Eigen::VectorXd a2 = A.rowwise().squaredNorm();
    const Eigen::VectorXd b2 = B.rowwise().squaredNorm();
    Eigen::MatrixXd d2 = -2.0 * (A * B.transpose());
    d2.colwise() += a2;
    d2.rowwise() += b2.transpose();
    return d2.cwiseMax(0.0);
}

}  // namespace

Eigen::MatrixXd se_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double sf2,
                          double length) {
    // Plagemann Eq. 4: k(xp, xq) = sf^2 exp(-|xp - xq|^2 / (2 l^2)).
    return sf2 * (squared_distances(A, B) * (-0.5 / (length * length))).array().exp().matrix();
}

double negative_log_marginal_likelihood(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                        const GpHyper& h, Eigen::Vector3d* gradient) {
    const auto n = X.rows();
    const double sf2 = std::exp(2.0 * h.log_sf), l = std::exp(h.log_l);
    const double sn2 = std::exp(2.0 * h.log_sn);
    const Eigen::MatrixXd d2 = squared_distances(X, X);
    const Eigen::MatrixXd kf = sf2 * (d2 * (-0.5 / (l * l))).array().exp().matrix();
    Eigen::MatrixXd k = kf;
    k.diagonal().array() += sn2;
    const Eigen::LLT<Eigen::MatrixXd> llt(k);
    if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
    const Eigen::VectorXd alpha = llt.solve(y);
    const Eigen::MatrixXd lower = llt.matrixL();
    // R&W Eq. 2.30: 1/2 y^T K^-1 y + 1/2 log|K| + n/2 log 2 pi.
    const double nlml = 0.5 * y.dot(alpha) + lower.diagonal().array().log().sum() +
                        0.5 * static_cast<double>(n) * std::log(2.0 * std::numbers::pi);
    if (gradient) {
        // R&W Eq. 5.9: dNLML/dtheta = -1/2 tr((alpha alpha^T - K^-1) dK/dtheta).
        Eigen::MatrixXd w = -llt.solve(Eigen::MatrixXd::Identity(n, n));
        w.noalias() += alpha * alpha.transpose();
        (*gradient)(0) = -0.5 * (w.cwiseProduct(kf)).sum() * 2.0;
        (*gradient)(1) = -0.5 * (w.cwiseProduct(kf.cwiseProduct(d2) / (l * l))).sum();
        (*gradient)(2) = -0.5 * w.trace() * 2.0 * sn2;
    }
    return nlml;
}

void HyperFitConfig::validate() const {
    if (max_iterations < 1) throw std::invalid_argument("HyperFitConfig.max_iterations: >= 1");
    if (!(gradient_tol > 0.0)) throw std::invalid_argument("HyperFitConfig.gradient_tol: > 0");
    if (!std::isfinite(min_log_noise))
        throw std::invalid_argument("HyperFitConfig.min_log_noise: must be finite");
}

HyperFitResult fit_hyperparameters(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                   const GpHyper& start, const HyperFitConfig& cfg) {
    cfg.validate();
    // Plagemann III-A: "starting from an initial guess, we apply conjugate gradient based
    // optimization"; here BFGS with a backtracking (Armijo) line search, in log space.
    const auto clamp = [&](Eigen::Vector3d v) {
        v = v.cwiseMax(-12.0).cwiseMin(12.0);
        v(2) = std::max(v(2), cfg.min_log_noise);
        return v;
    };
    const double n = static_cast<double>(std::max<Eigen::Index>(1, X.rows()));
    Eigen::Vector3d x = clamp(start.vec()), g;
    double f = negative_log_marginal_likelihood(X, y, GpHyper::from(x), &g);
    if (!std::isfinite(f)) throw std::invalid_argument("GP: the start hyperparameters fail");
    Eigen::Matrix3d hinv = Eigen::Matrix3d::Identity() / n;
    HyperFitResult out;
    for (int it = 0; it < cfg.max_iterations; ++it) {
        out.iterations = it + 1;
        if (g.cwiseAbs().maxCoeff() / n < cfg.gradient_tol) {
            out.converged = true;
            break;
        }
        Eigen::Vector3d p = -hinv * g;
        if (g.dot(p) >= 0.0) {  // not a descent direction: restart from steepest descent
            hinv = Eigen::Matrix3d::Identity() / n;
            p = -hinv * g;
        }
        if (p.norm() > 2.0) p *= 2.0 / p.norm();  // at most a factor e^2 per step
        double t = 1.0, f_new = f;
        Eigen::Vector3d x_new = x, g_new = g;
        bool accepted = false;
        for (int k = 0; k < 40; ++k, t *= 0.5) {
            x_new = clamp(x + t * p);
            f_new = negative_log_marginal_likelihood(X, y, GpHyper::from(x_new), &g_new);
            if (std::isfinite(f_new) && f_new <= f + 1e-4 * g.dot(x_new - x)) {
                accepted = true;
                break;
            }
        }
        if (!accepted) {
            out.converged = true;  // no further decrease along any step: a (bounded) minimum
            break;
        }
        const Eigen::Vector3d s = x_new - x, yv = g_new - g;
        const double sy = s.dot(yv);
        if (sy > 1e-12) {  // BFGS update of the inverse Hessian (Nocedal & Wright Eq. 6.17)
            const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
            const double rho = 1.0 / sy;
            hinv = (i3 - rho * s * yv.transpose()) * hinv * (i3 - rho * yv * s.transpose()) +
                   rho * s * s.transpose();
        }
        const double df = f - f_new;
        x = x_new, g = g_new, f = f_new;
        if (df < 1e-10 * std::max(1.0, std::abs(f))) {
            out.converged = true;
            break;
        }
    }
    out.hyper = GpHyper::from(x);
    out.nlml = f;
    return out;
}

InputScaler InputScaler::fit(const Eigen::MatrixXd& X) {
    if (X.rows() < 2) throw std::invalid_argument("GP: need at least 2 training points");
    if (!X.allFinite()) throw std::invalid_argument("GP: a feature is NaN or infinite");
    InputScaler s;
    s.mean = X.colwise().mean().transpose();
    s.inv_std.resize(X.cols());
    bool any = false;
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
        const double var = (X.col(j).array() - s.mean(j)).square().mean();
        const bool constant = !(var > 1e-18 * std::max(1.0, s.mean(j) * s.mean(j)));
        s.inv_std(j) = constant ? 0.0 : 1.0 / std::sqrt(var);
        any = any || !constant;
    }
    if (!any)
        throw std::invalid_argument(
            "GP: degenerate kernel: every feature has the same value in all training points");
    return s;
}

Eigen::MatrixXd InputScaler::apply(const Eigen::MatrixXd& X) const {
    if (X.cols() != mean.size())
        throw std::invalid_argument("GP: feature count differs from the model's");
    if (!X.allFinite()) throw std::invalid_argument("GP: a feature is NaN or infinite");
    return (X.rowwise() - mean.transpose()).array().rowwise() * inv_std.transpose().array();
}

void ExactGp::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const GpHyper& h) {
    if (X.rows() != y.size()) throw std::invalid_argument("GP: X and y sizes differ");
    if (!y.allFinite()) throw std::invalid_argument("GP: a target is NaN or infinite");
    scaler_ = InputScaler::fit(X);
    h_ = h;
    Xs_ = scaler_.apply(X);
    y_mean_ = y.mean();
    Eigen::MatrixXd k = se_kernel(Xs_, Xs_, std::exp(2 * h.log_sf), std::exp(h.log_l));
    k.diagonal().array() += std::exp(2 * h.log_sn);
    const Eigen::LLT<Eigen::MatrixXd> llt(k);
    if (llt.info() != Eigen::Success) throw std::invalid_argument("GP: K is not positive definite");
    L_ = llt.matrixL();
    alpha_ = llt.solve((y.array() - y_mean_).matrix());
}

GpPrediction ExactGp::predict(const Eigen::MatrixXd& Xq) const {
    const double sf2 = std::exp(2 * h_.log_sf), sn2 = std::exp(2 * h_.log_sn);
    const Eigen::MatrixXd ks = se_kernel(scaler_.apply(Xq), Xs_, sf2, std::exp(h_.log_l));
    GpPrediction out;
    out.mean = (ks * alpha_).array() + y_mean_;  // Plagemann Eq. 2
    const Eigen::MatrixXd v = L_.triangularView<Eigen::Lower>().solve(ks.transpose());
    // Plagemann Eq. 3, plus the noise of the observed range.
    out.variance = (sf2 - v.colwise().squaredNorm().array()).max(0.0) + sn2;
    return out;
}

SparseGp::SparseGp(Parts parts) : p_(std::move(parts)) {
    const auto m = p_.Zs.rows();
    if (p_.w.size() != m || p_.V.rows() != m || p_.V.cols() != m ||
        p_.Zs.cols() != p_.scaler.mean.size() || p_.scaler.inv_std.size() != p_.scaler.mean.size())
        throw std::invalid_argument("SparseGp: the stored parts' sizes disagree");
}

void SparseGp::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::MatrixXd& Z,
                   const GpHyper& h, const InputScaler& scaler) {
    if (X.rows() != y.size()) throw std::invalid_argument("GP: X and y sizes differ");
    if (!y.allFinite()) throw std::invalid_argument("GP: a target is NaN or infinite");
    if (Z.rows() < 1 || Z.cols() != X.cols())
        throw std::invalid_argument("SparseGp: bad inducing inputs");
    p_.scaler = scaler;
    p_.hyper = h;
    p_.y_mean = y.mean();
    p_.Zs = scaler.apply(Z);
    const double sf2 = std::exp(2 * h.log_sf), l = std::exp(h.log_l);
    const double sn2 = std::exp(2 * h.log_sn);
    const auto m = p_.Zs.rows();
    Eigen::MatrixXd kuu = se_kernel(p_.Zs, p_.Zs, sf2, l);
    kuu.diagonal().array() += 1e-6 * sf2;  // jitter: inducing inputs may nearly coincide
    // DTC: Sigma = (Kuu + sn^-2 Kuf Kfu)^-1; accumulate A = sn^2 Kuu + Kuf Kfu and Kuf y in
    // blocks, so Kuf (m x n) is never held whole.
    Eigen::MatrixXd a = sn2 * kuu;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
    const Eigen::Index block = 4096;
    for (Eigen::Index r0 = 0; r0 < X.rows(); r0 += block) {
        const Eigen::Index nr = std::min(block, X.rows() - r0);
        const Eigen::MatrixXd kfu = se_kernel(scaler.apply(X.middleRows(r0, nr)), p_.Zs, sf2, l);
        a.selfadjointView<Eigen::Lower>().rankUpdate(kfu.transpose());
        b.noalias() += kfu.transpose() * (y.segment(r0, nr).array() - p_.y_mean).matrix();
    }
    a = a.selfadjointView<Eigen::Lower>();
    const Eigen::LLT<Eigen::MatrixXd> llt_a(a), llt_u(kuu);
    if (llt_a.info() != Eigen::Success || llt_u.info() != Eigen::Success)
        throw std::invalid_argument("SparseGp: the inducing kernel is not positive definite");
    p_.w = llt_a.solve(b);  // sn^-2 Sigma Kuf y = A^-1 Kuf y
    const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(m, m);
    p_.V = sn2 * llt_a.solve(eye) - llt_u.solve(eye);
    p_.V = 0.5 * (p_.V + p_.V.transpose()).eval();
}

GpPrediction SparseGp::predict(const Eigen::MatrixXd& Xq) const {
    const GpHyper& h = p_.hyper;
    const double sf2 = std::exp(2 * h.log_sf), sn2 = std::exp(2 * h.log_sn);
    const Eigen::MatrixXd ks = se_kernel(p_.scaler.apply(Xq), p_.Zs, sf2, std::exp(h.log_l));
    GpPrediction out;
    out.mean = (ks * p_.w).array() + p_.y_mean;
    out.variance = (sf2 + (ks * p_.V).cwiseProduct(ks).rowwise().sum().array()).max(0.0) + sn2;
    return out;
}

Eigen::MatrixXd random_rows(const Eigen::MatrixXd& X, int m, std::uint64_t seed,
                            const Eigen::VectorXd* y_in, Eigen::VectorXd* y_out) {
    const auto n = static_cast<std::size_t>(X.rows());
    std::vector<std::size_t> idx(n);
    for (std::size_t i = 0; i < n; ++i) idx[i] = i;
    const std::size_t k = std::min(n, static_cast<std::size_t>(std::max(0, m)));
    std::mt19937_64 rng(seed);  // the engine's sequence is fixed by the standard
    for (std::size_t i = 0; i < k; ++i) std::swap(idx[i], idx[i + rng() % (n - i)]);
    Eigen::MatrixXd out(static_cast<Eigen::Index>(k), X.cols());
    if (y_out) y_out->resize(static_cast<Eigen::Index>(k));
    for (std::size_t i = 0; i < k; ++i) {
        out.row(static_cast<Eigen::Index>(i)) = X.row(static_cast<Eigen::Index>(idx[i]));
        if (y_in && y_out)
            (*y_out)(static_cast<Eigen::Index>(i)) = (*y_in)(static_cast<Eigen::Index>(idx[i]));
    }
    return out;
}

}  // namespace monoscan::classify
