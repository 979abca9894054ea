#pragma once
// Gaussian-process regression with the squared-exponential kernel (Plagemann et al. III-A,
// Eqs. 1-4; Rasmussen & Williams ch. 2 and 5):
//   k(xp, xq) = sf^2 exp(-|xp - xq|^2 / (2 l^2)),  y = f(x) + N(0, sn^2)
//   mean  mu = k*^T (K + sn^2 I)^-1 y,   var = k(x*, x*) - k*^T (K + sn^2 I)^-1 k*  (+ sn^2)
// Hyperparameters (sf, l, sn) minimise the negative log marginal likelihood, with its analytic
// gradient, by quasi-Newton (BFGS with a backtracking line search) in log space; the paper uses
// conjugate gradients, the choice of the gradient method does not change the optimum.
//
// Inputs are standardised (per dimension, to zero mean and unit variance over the training
// set) and targets centred before the GP sees them, so that one isotropic length scale (the
// paper's Eq. 4) suits inputs of different units. A dimension that is constant over the
// training set is left out of the distances; when every dimension is constant the kernel is
// degenerate and fitting throws.
//
// Exact GPs cost O(n^3); training sets of a few hundred thousand columns use SparseGp, the
// deterministic training conditional (DTC, Quinonero-Candela & Rasmussen 2005) on m inducing
// inputs: O(n m^2) to train, O(m^2) per prediction with variance.

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace monoscan::classify {

/// Hyperparameters in log space (the optimiser's coordinates).
struct GpHyper {
    double log_sf = 0.0;   ///< log signal standard deviation (target units)
    double log_l = 0.0;    ///< log length scale (standardised input units)
    double log_sn = -1.0;  ///< log noise standard deviation (target units)
    Eigen::Vector3d vec() const { return {log_sf, log_l, log_sn}; }
    static GpHyper from(const Eigen::Vector3d& v) { return {v(0), v(1), v(2)}; }
};

/// Squared-exponential kernel matrix between the rows of A and of B (inputs already scaled).
Eigen::MatrixXd se_kernel(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double sf2,
                          double length);

/// Negative log marginal likelihood of targets y (n) at inputs X (n x d) under `h`, and its
/// gradient with respect to (log_sf, log_l, log_sn) when `gradient` is not null (R&W Eq. 5.9).
/// Returns +inf when K + sn^2 I is not positive definite.
double negative_log_marginal_likelihood(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                        const GpHyper& h, Eigen::Vector3d* gradient);

struct HyperFitConfig {
    int max_iterations = 60;      ///< BFGS iterations
    double gradient_tol = 1e-5;   ///< stop when |gradient|_inf / n is below
    double min_log_noise = -6.0;  ///< floor on log sn (keeps K + sn^2 I well conditioned)
    void validate() const;        ///< throws std::invalid_argument naming the field
};

struct HyperFitResult {
    GpHyper hyper;
    double nlml = 0.0;
    int iterations = 0;
    bool converged = false;
};

/// Minimises the NLML from `start`. X, y as negative_log_marginal_likelihood (scaled, centred).
HyperFitResult fit_hyperparameters(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                   const GpHyper& start, const HyperFitConfig& cfg = {});

/// Per-dimension standardisation of the inputs; a constant dimension gets scale 0 (left out).
struct InputScaler {
    Eigen::VectorXd mean;
    Eigen::VectorXd inv_std;  ///< 1/std, 0 for a constant dimension
    /// Throws std::invalid_argument for NaN/inf inputs, and when every dimension is constant
    /// ("degenerate kernel: all features equal").
    static InputScaler fit(const Eigen::MatrixXd& X);
    Eigen::MatrixXd apply(const Eigen::MatrixXd& X) const;
};

/// Prediction at query points: mean and variance of the observed target (latent variance plus
/// the noise sn^2, since what is compared is a measured range).
struct GpPrediction {
    Eigen::VectorXd mean;
    Eigen::VectorXd variance;
};

/// The exact GP: for small data, and as the reference for SparseGp.
class ExactGp {
  public:
    /// Inputs raw (the scaler is fitted here), targets raw (centred here).
    void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const GpHyper& h);
    GpPrediction predict(const Eigen::MatrixXd& Xq) const;
    const InputScaler& scaler() const { return scaler_; }

  private:
    InputScaler scaler_;
    GpHyper h_;
    double y_mean_ = 0.0;
    Eigen::MatrixXd Xs_;
    Eigen::VectorXd alpha_;
    Eigen::MatrixXd L_;  // Cholesky factor of K + sn^2 I
};

/// DTC sparse GP on inducing inputs Z (rows, raw units). The model is fully described by the
/// stored parts (scaler, hyper, y_mean, Z, w, V): mean = k_*u^T w + y_mean,
/// variance = sf^2 + k_*u^T V k_*u + sn^2 with V = (Kuu + sn^-2 Kuf Kfu)^-1 - Kuu^-1.
class SparseGp {
  public:
    struct Parts {
        InputScaler scaler;
        GpHyper hyper;
        double y_mean = 0.0;
        Eigen::MatrixXd Zs;  ///< inducing inputs, scaled (m x d)
        Eigen::VectorXd w;   ///< m
        Eigen::MatrixXd V;   ///< m x m
    };
    SparseGp() = default;
    explicit SparseGp(Parts parts);
    /// X (n x d) raw, y (n) raw; Z chosen by the caller (e.g. choose_inducing). Throws
    /// std::invalid_argument on size mismatch or when the factorisation fails.
    void fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::MatrixXd& Z,
             const GpHyper& h, const InputScaler& scaler);
    GpPrediction predict(const Eigen::MatrixXd& Xq) const;
    const Parts& parts() const { return p_; }

  private:
    Parts p_;
};

/// m rows of X drawn without replacement (fixed seed), as the inducing inputs or the subset
/// the hyperparameters are fitted on. Returns all of X when m >= rows.
Eigen::MatrixXd random_rows(const Eigen::MatrixXd& X, int m, std::uint64_t seed,
                            const Eigen::VectorXd* y_in = nullptr,
                            Eigen::VectorXd* y_out = nullptr);

}  // namespace monoscan::classify
