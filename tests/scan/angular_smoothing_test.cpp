#include "scan/angular_smoothing.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace monoscan::scan {
namespace {

TEST(AngularSmoothing, ReducesIndependentNoiseAndKeepsASmoothScan) {
    const int n = 180;
    std::vector<double> truth(n), noisy(n), var(n, 0.04), ang(n);
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g(0.0, 0.2);
    for (int i = 0; i < n; ++i) {
        ang[static_cast<std::size_t>(i)] = -std::numbers::pi + 2 * std::numbers::pi * i / n;
        truth[static_cast<std::size_t>(i)] = 2.0 + std::sin(ang[static_cast<std::size_t>(i)]);
        noisy[static_cast<std::size_t>(i)] = truth[static_cast<std::size_t>(i)] + g(rng);
    }
    std::vector<double> smoothed = noisy;
    AngularSmoothingConfig cfg;
    cfg.length_rad = 0.3;
    smooth_scan(smoothed, var, ang, cfg);
    double before = 0, after = 0;
    for (int i = 0; i < n; ++i) {
        before +=
            std::pow(noisy[static_cast<std::size_t>(i)] - truth[static_cast<std::size_t>(i)], 2);
        after +=
            std::pow(smoothed[static_cast<std::size_t>(i)] - truth[static_cast<std::size_t>(i)], 2);
    }
    EXPECT_LT(after, 0.4 * before);
    // Periodic: the first and last beams are neighbours, so they come out close.
    EXPECT_NEAR(smoothed.front(), smoothed.back(), 0.15);
    // A constant scan stays constant.
    std::vector<double> flat(n, 3.0);
    smooth_scan(flat, var, ang, cfg);
    for (double v : flat) EXPECT_NEAR(v, 3.0, 1e-9);
    std::vector<double> bad_var(n, 0.0);
    EXPECT_THROW(smooth_scan(flat, bad_var, ang, cfg), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::scan
