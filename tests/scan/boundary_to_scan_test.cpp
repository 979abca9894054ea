#include "scan/boundary_to_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "camera/floor_projection.hpp"

namespace monoscan::scan {
namespace {

CameraModel test_camera() {
    CameraModel cam;  // 640x480, f = 525
    cam.mounting.height_m = 0.30;
    cam.mounting.pitch_rad = 0.20;
    cam.mounting.roll_rad = 0.02;
    return cam;
}

double bearing_at(const CameraModel& cam, int column, double row) {
    const auto p = camera::pixel_to_floor(cam, Eigen::Vector2d(column, row));
    return std::atan2(p->y(), p->x());
}

TEST(BeamColumns, UniformBearingsEachNearItsColumn) {
    const CameraModel cam = test_camera();
    for (const int count : {32, 0}) {
        const BeamLayout layout = beam_columns(cam, count, 20);
        const std::size_t n = count == 0 ? 640u : static_cast<std::size_t>(count);
        ASSERT_EQ(layout.columns.size(), n);
        EXPECT_GT(layout.angle_increment, 0.0);  // right to left, as ROS and CARMEN
        EXPECT_LT(layout.angle_min, 0.0);
        EXPECT_GT(layout.horizon_row, 100);
        EXPECT_LT(layout.horizon_row, 140);
        for (std::size_t i = 0; i < n; ++i) {
            const double nominal =
                layout.angle_min + static_cast<double>(i) * layout.angle_increment;
            const double actual = bearing_at(cam, layout.columns[i], layout.reference_row);
            // Within half a column's bearing step (~1/525 rad) of the nominal bearing.
            EXPECT_LE(std::abs(actual - nominal),
                      std::max(0.5 * std::abs(layout.angle_increment), 1.0 / 525.0))
                << "beam " << i;
            if (i > 0) {
                EXPECT_LE(layout.columns[i], layout.columns[i - 1]);
            }
        }
    }
}

TEST(BoundaryToScan, RangesFromInversePerspectiveMapping) {
    const CameraModel cam = test_camera();
    const BeamLayout layout = beam_columns(cam, 8, 20);
    segment::Boundary b;
    b.columns = layout.columns;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    b.rows = {400.0f, 300.0f, 250.0f, nan, 50.0f, 140.0f, 460.0f, 200.0f};
    b.raw_rows = b.rows;
    const ScanConfig config{.range_min_m = 0.1, .range_max_m = 3.0, .boundary_sigma_px = 2.0};
    const RangeScan scan = boundary_to_scan(b, layout, cam, config, 12.5);
    scan.validate();
    EXPECT_DOUBLE_EQ(scan.stamp, 12.5);
    EXPECT_DOUBLE_EQ(scan.angle_min, layout.angle_min);
    ASSERT_EQ(scan.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
        if (std::isnan(b.rows[i]) || b.rows[i] < static_cast<float>(layout.horizon_row)) {
            EXPECT_TRUE(std::isinf(scan.ranges[i])) << i;  // free: no floor boundary seen
            continue;
        }
        const auto p = camera::pixel_to_floor(cam, Eigen::Vector2d(b.columns[i], b.rows[i] + 0.5));
        ASSERT_TRUE(p);
        const double expected = p->norm();
        if (expected > config.range_max_m) {
            EXPECT_TRUE(std::isinf(scan.ranges[i])) << i;
            EXPECT_TRUE(std::isnan(scan.sigmas[i])) << i;
        } else {
            EXPECT_NEAR(scan.ranges[i], expected, 1e-5) << i;
            EXPECT_NEAR(scan.sigmas[i],
                        camera::range_sigma_for_pixel_error(
                            cam, Eigen::Vector2d(b.columns[i], b.rows[i] + 0.5), 2.0),
                        1e-5);
            EXPECT_GT(scan.sigmas[i], 0.0f);
        }
    }
    // Farther boundaries (smaller rows) have larger sigmas.
    EXPECT_GT(scan.sigmas[2], scan.sigmas[0]);
}

TEST(BoundaryToScan, BelowRangeMinIsInvalid) {
    const CameraModel cam = test_camera();
    const BeamLayout layout = beam_columns(cam, 1, 20);
    segment::Boundary b{layout.columns, {479.0f}, {479.0f}, {}};
    const RangeScan scan = boundary_to_scan(b, layout, cam, {.range_min_m = 2.0});
    EXPECT_TRUE(std::isnan(scan.ranges[0]));
}

TEST(BoundaryToScan, FittedRowRangeModel) {
    const CameraModel cam = test_camera();
    const BeamLayout layout = beam_columns(cam, 3, 20);
    std::vector<std::pair<double, double>> pairs;
    for (int row = 180; row < 480; row += 30) pairs.emplace_back(row, 100.0 / (row - 130.0) + 0.1);
    const camera::RowRangeFit fit = camera::fit_row_range(pairs);
    ASSERT_TRUE(fit.ok) << fit.reason;
    segment::Boundary b{layout.columns, {300.0f, 299.5f, 120.0f}, {}, {}};
    const RangeScan scan = boundary_to_scan(b, layout, fit, {.range_max_m = 10.0});
    EXPECT_NEAR(scan.ranges[0], 100.0 / (300.5 - 130.0) + 0.1, 1e-3);
    EXPECT_NEAR(scan.ranges[1], 100.0 / (300.0 - 130.0) + 0.1, 1e-3);
    EXPECT_TRUE(std::isinf(scan.ranges[2]));  // above the fitted horizon
    EXPECT_GT(scan.sigmas[0], 0.0f);
    camera::RowRangeFit bad;
    EXPECT_THROW(boundary_to_scan(b, layout, bad, {}), std::invalid_argument);
}

TEST(BoundaryToScan, ConvenienceLayoutFromTheBoundaryColumns) {
    const CameraModel cam = test_camera();
    segment::Boundary b{{540, 320, 100}, {300.0f, 300.0f, 300.0f}, {}, {}};
    const RangeScan scan = boundary_to_scan(b, cam, ScanConfig{});
    ASSERT_EQ(scan.size(), 3u);
    EXPECT_LT(scan.angle_min, 0.0);
    EXPECT_GT(scan.angle_increment, 0.0);
    EXPECT_NEAR(scan.ranges[1], boundary_range(cam, 320, 300.0), 1e-5);
}

TEST(BoundaryToScan, RangesComeFromTheEdgeRowsWhenGiven) {
    // The boundary row is the edge's pixel row; the range comes from where the edge lies.
    const CameraModel cam = test_camera();
    const BeamLayout layout = beam_columns(cam, 2, 20);
    segment::Boundary b{layout.columns, {300.0f, 250.0f}, {}, {299.6f, 250.0f}};
    const RangeScan scan = boundary_to_scan(b, layout, cam, ScanConfig{});
    EXPECT_NEAR(scan.ranges[0], boundary_range(cam, layout.columns[0], 299.6), 1e-5);
    EXPECT_GT(std::abs(scan.ranges[0] - boundary_range(cam, layout.columns[0], 300.0)), 1e-3);
    EXPECT_NEAR(scan.ranges[1], boundary_range(cam, layout.columns[1], 250.0), 1e-5);
    b.edge_rows.pop_back();  // one edge row short
    EXPECT_THROW(boundary_to_scan(b, layout, cam, ScanConfig{}), std::invalid_argument);
}

TEST(BoundaryToScan, BadInputIsRejected) {
    CameraModel up = test_camera();
    up.mounting.pitch_rad = -0.6;  // looks up: the horizon is below the image
    EXPECT_THROW(beam_columns(up, 32, 20), std::invalid_argument);
    const CameraModel cam = test_camera();
    const BeamLayout layout = beam_columns(cam, 4, 20);
    segment::Boundary b{{1, 2}, {1.0f, 2.0f}, {}, {}};
    EXPECT_THROW(boundary_to_scan(b, layout, cam, ScanConfig{}), std::invalid_argument);
    EXPECT_THROW(boundary_to_scan(segment::Boundary{}, cam, ScanConfig{}), std::invalid_argument);
    EXPECT_THROW(ScanConfig{.range_max_m = -1.0}.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::scan
