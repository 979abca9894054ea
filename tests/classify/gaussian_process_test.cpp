#include "classify/gaussian_process.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace monoscan::classify {
namespace {

// y = sin(2 x0) + 0.5 x1 + noise on n points in [-2, 2]^2.
void make_data(int n, double noise, std::uint64_t seed, Eigen::MatrixXd& X, Eigen::VectorXd& y) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    std::normal_distribution<double> g(0.0, noise);
    X.resize(n, 2);
    y.resize(n);
    for (int i = 0; i < n; ++i) {
        X(i, 0) = u(rng), X(i, 1) = u(rng);
        y(i) = std::sin(2.0 * X(i, 0)) + 0.5 * X(i, 1) + g(rng);
    }
}

double slow_kernel(const Eigen::RowVectorXd& a, const Eigen::RowVectorXd& b, double sf2, double l) {
    return sf2 * std::exp(-(a - b).squaredNorm() / (2 * l * l));
}

TEST(GaussianProcess, ExactMatchesDirectInverseOnTinyData) {
    Eigen::MatrixXd X, Xq;
    Eigen::VectorXd y, yq;
    make_data(9, 0.1, 1, X, y);
    make_data(5, 0.0, 2, Xq, yq);
    const GpHyper h{std::log(0.8), std::log(0.7), std::log(0.2)};
    ExactGp gp;
    gp.fit(X, y, h);
    const GpPrediction p = gp.predict(Xq);
    // Reference: Plagemann Eqs. 2-3 with an explicit inverse, every kernel entry by a loop.
    const Eigen::MatrixXd xs = gp.scaler().apply(X), qs = gp.scaler().apply(Xq);
    const double sf2 = 0.64, l = 0.7, sn2 = 0.04;
    Eigen::MatrixXd k(9, 9);
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j)
            k(i, j) = slow_kernel(xs.row(i), xs.row(j), sf2, l) + (i == j ? sn2 : 0.0);
    const Eigen::MatrixXd kinv = k.inverse();
    const double ym = y.mean();
    for (int q = 0; q < 5; ++q) {
        Eigen::VectorXd ks(9);
        for (int i = 0; i < 9; ++i) ks(i) = slow_kernel(qs.row(q), xs.row(i), sf2, l);
        EXPECT_NEAR(p.mean(q), ks.dot(kinv * (y.array() - ym).matrix()) + ym, 1e-9);
        EXPECT_NEAR(p.variance(q), sf2 - ks.dot(kinv * ks) + sn2, 1e-9);
    }
}

TEST(GaussianProcess, NlmlMatchesDirectFormulaAndGradientMatchesFiniteDifferences) {
    Eigen::MatrixXd X;
    Eigen::VectorXd y;
    make_data(30, 0.2, 3, X, y);
    const GpHyper h{std::log(1.1), std::log(0.6), std::log(0.3)};
    Eigen::Vector3d g;
    const double f = negative_log_marginal_likelihood(X, y, h, &g);
    Eigen::MatrixXd k = se_kernel(X, X, std::exp(2 * h.log_sf), std::exp(h.log_l));
    k.diagonal().array() += std::exp(2 * h.log_sn);
    const double direct = 0.5 * y.dot(k.inverse() * y) + 0.5 * std::log(k.determinant()) +
                          15.0 * std::log(2 * std::numbers::pi);
    EXPECT_NEAR(f, direct, 1e-8);
    for (int j = 0; j < 3; ++j) {
        Eigen::Vector3d v = h.vec(), w = h.vec();
        v(j) += 1e-5, w(j) -= 1e-5;
        const double fd = (negative_log_marginal_likelihood(X, y, GpHyper::from(v), nullptr) -
                           negative_log_marginal_likelihood(X, y, GpHyper::from(w), nullptr)) /
                          2e-5;
        EXPECT_NEAR(g(j), fd, 1e-5 * std::max(1.0, std::abs(fd))) << "parameter " << j;
    }
}

TEST(GaussianProcess, HyperparameterFitReachesAStationaryPointAndFindsTheNoise) {
    Eigen::MatrixXd X;
    Eigen::VectorXd y;
    make_data(200, 0.1, 4, X, y);
    const InputScaler s = InputScaler::fit(X);
    const Eigen::VectorXd yc = (y.array() - y.mean()).matrix();
    const GpHyper start{0.0, 0.0, std::log(0.5)};
    const double f0 = negative_log_marginal_likelihood(s.apply(X), yc, start, nullptr);
    const HyperFitResult r = fit_hyperparameters(s.apply(X), yc, start);
    EXPECT_LT(r.nlml, f0 - 50.0);
    Eigen::Vector3d g;
    negative_log_marginal_likelihood(s.apply(X), yc, r.hyper, &g);
    EXPECT_LT(g.cwiseAbs().maxCoeff(), 0.05);
    EXPECT_NEAR(std::exp(r.hyper.log_sn), 0.1, 0.03);  // the noise the data were drawn with
}

TEST(GaussianProcess, SparseWithEveryPointInducingEqualsExact) {
    Eigen::MatrixXd X, Xq;
    Eigen::VectorXd y, yq;
    make_data(40, 0.1, 5, X, y);
    make_data(20, 0.0, 6, Xq, yq);
    const GpHyper h{std::log(1.0), std::log(0.5), std::log(0.1)};
    ExactGp exact;
    exact.fit(X, y, h);
    SparseGp sparse;
    sparse.fit(X, y, X, h, exact.scaler());
    const GpPrediction a = exact.predict(Xq), b = sparse.predict(Xq);
    // DTC with Z = X is the exact GP up to the inducing jitter (1e-6 sf^2).
    EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_LT((a.variance - b.variance).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(GaussianProcess, SparseOnASubsetIsCloseToExact) {
    Eigen::MatrixXd X, Xq;
    Eigen::VectorXd y, yq;
    make_data(400, 0.1, 7, X, y);
    make_data(100, 0.0, 8, Xq, yq);
    const GpHyper h{std::log(1.0), std::log(0.6), std::log(0.1)};
    ExactGp exact;
    exact.fit(X, y, h);
    SparseGp sparse;
    sparse.fit(X, y, random_rows(X, 60, 9), h, exact.scaler());
    const GpPrediction a = exact.predict(Xq), b = sparse.predict(Xq);
    const double rms_gap = std::sqrt((a.mean - b.mean).squaredNorm() / 100.0);
    const double rms_err = std::sqrt((a.mean - yq).squaredNorm() / 100.0);
    EXPECT_LT(rms_gap, 0.05);  // against a signal of amplitude ~1.4
    EXPECT_LT(rms_err, 0.1);
    EXPECT_TRUE((b.variance.array() >= 0.01 - 1e-12).all());  // never below the noise
}

TEST(GaussianProcess, VarianceGrowsAwayFromTheDataToThePrior) {
    Eigen::MatrixXd X;
    Eigen::VectorXd y;
    make_data(50, 0.1, 10, X, y);
    const GpHyper h{std::log(2.0), std::log(0.5), std::log(0.1)};
    ExactGp gp;
    gp.fit(X, y, h);
    Eigen::MatrixXd q(2, 2);
    q << X(0, 0), X(0, 1), 100.0, 100.0;
    const GpPrediction p = gp.predict(q);
    EXPECT_LT(p.variance(0), 0.05);
    EXPECT_NEAR(p.variance(1), 4.0 + 0.01, 1e-9);
    EXPECT_NEAR(p.mean(1), y.mean(), 1e-9);
}

TEST(GaussianProcess, BadInputIsRefusedWithAPlainMessage) {
    Eigen::MatrixXd X = Eigen::MatrixXd::Constant(10, 3, 2.0);
    Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(10, 0, 1);
    try {
        InputScaler::fit(X);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("degenerate kernel"), std::string::npos);
    }
    X(3, 1) = std::nan("");
    EXPECT_THROW(InputScaler::fit(X), std::invalid_argument);
    ExactGp gp;
    Eigen::MatrixXd ok = Eigen::MatrixXd::Random(10, 2);
    y(2) = std::nan("");
    EXPECT_THROW(gp.fit(ok, y, GpHyper{}), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::classify
