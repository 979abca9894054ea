#include "camera/range_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "camera/floor_projection.hpp"

namespace monoscan::camera {
namespace {

CameraModel pitched_camera() {
    CameraModel cam;
    cam.mounting.height_m = 0.35;
    cam.mounting.pitch_rad = 12 * std::numbers::pi / 180;
    return cam;
}

TEST(RowRange, ExactForAPitchedPinholeCamera) {
    // Without distortion D(row) at the centre column is exactly m / (row - horizon) + b with
    // horizon = cy - fy tan(pitch), m = h fy (1 + tan^2), b = -h tan(pitch).
    const CameraModel cam = pitched_camera();
    std::vector<std::pair<double, double>> pairs;
    for (double row : {300.0, 340.0, 380.0, 420.0, 470.0})
        pairs.emplace_back(row, floor_range(cam, {cam.cx, row}));
    const RowRangeFit fit = fit_row_range(pairs);
    ASSERT_TRUE(fit.ok) << fit.reason;
    const double tp = std::tan(cam.mounting.pitch_rad);
    EXPECT_NEAR(fit.horizon_row, cam.cy - cam.fy * tp, 1e-4);
    EXPECT_NEAR(fit.m, cam.mounting.height_m * cam.fy * (1 + tp * tp), 1e-3);
    EXPECT_NEAR(fit.b, -cam.mounting.height_m * tp, 1e-6);
    EXPECT_LT(fit.rms_m, 1e-8);
}

TEST(RowRange, FivePairsGiveOnePercentUpToFiveMetres) {
    CameraModel cam = pitched_camera();
    cam.distortion = {-0.1, 0.02, 0, 0, 0};
    std::mt19937 rng(3);
    std::normal_distribution<double> row_noise(0.0, 0.3);
    std::vector<std::pair<double, double>> pairs;
    for (double d : {0.8, 1.2, 2.0, 3.0, 4.5}) {
        const auto px = floor_to_pixel(cam, {d, 0.0});
        ASSERT_TRUE(px);
        pairs.emplace_back(px->y() + row_noise(rng), d);
    }
    const RowRangeFit fit = fit_row_range(pairs);
    ASSERT_TRUE(fit.ok) << fit.reason;
    for (double d = 0.7; d <= 5.0; d += 0.1) {
        const auto px = floor_to_pixel(cam, {d, 0.0});
        EXPECT_NEAR(range_from_row(fit, px->y()), d, 0.01 * d) << "at " << d << " m";
    }
    EXPECT_EQ(fit.residuals_m.size(), 5u);
    EXPECT_TRUE(std::isinf(range_from_row(fit, fit.horizon_row - 1)));
}

TEST(RowRange, RejectsDegenerateInput) {
    EXPECT_FALSE(fit_row_range({{300, 1.0}, {320, 0.8}}).ok);
    EXPECT_FALSE(fit_row_range({{300, 1.0}, {300, 1.1}, {300.5, 0.9}, {300, 1.0}, {301, 1}}).ok);
    EXPECT_FALSE(fit_row_range({{300, 1.0}, {320, -0.8}, {330, 0.7}}).ok);
    EXPECT_FALSE(fit_row_range({{300, 1.0}, {320, NAN}, {330, 0.7}}).ok);
    // Distances growing downward are not a floor.
    const RowRangeFit up = fit_row_range({{300, 1.0}, {340, 2.0}, {380, 3.0}, {420, 4.0}});
    EXPECT_FALSE(up.ok);
    EXPECT_FALSE(up.reason.empty());
    EXPECT_THROW(range_from_row(up, 400), std::invalid_argument);
}

TEST(RangeSigma, MatchesTheClosedFormForALevelCamera) {
    // D = h fy / (v - cy) => dD/dv = -D^2 / (h fy).
    CameraModel cam;
    cam.mounting.height_m = 0.3;
    for (double v : {260.0, 300.0, 400.0}) {
        const double D = floor_range(cam, {cam.cx, v});
        EXPECT_NEAR(D, 0.3 * cam.fy / (v - cam.cy), 1e-9);
        EXPECT_NEAR(range_sigma_for_pixel_error(cam, {cam.cx, v}, 2.0),
                    2.0 * D * D / (0.3 * cam.fy), 1e-5 * D);
    }
    EXPECT_TRUE(std::isinf(range_sigma_for_pixel_error(cam, {cam.cx, cam.cy - 5}, 1.0)));
    EXPECT_THROW(range_sigma_for_pixel_error(cam, {cam.cx, 300}, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::camera
