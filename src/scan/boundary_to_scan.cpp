#include "scan/boundary_to_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "camera/floor_projection.hpp"

namespace monoscan::scan {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The first row (from the top) that sees the floor in column `column`; height when none.
int first_floor_row(const CameraModel& camera, double column) {
    for (int r = 0; r < camera.height; ++r) {
        if (camera::pixel_to_floor(camera, Eigen::Vector2d(column, r))) return r;
    }
    return camera.height;
}

struct ColumnBearings {
    double reference_row = 0.0;
    int horizon_row = 0;
    std::vector<double> bearing;  // per image column, at the reference row
};

// Bearings of every column at a reference row halfway between the horizon and the bottom.
ColumnBearings column_bearings(const CameraModel& camera) {
    camera.validate();
    const int horizon = first_floor_row(camera, camera.cx);
    if (horizon >= camera.height - 1) {
        throw std::invalid_argument(
            "camera: the horizon is at or below the bottom of the image, so no image row sees "
            "the floor (check the mounting pitch)");
    }
    ColumnBearings out;
    out.horizon_row = std::min(
        {horizon, first_floor_row(camera, 0.0), first_floor_row(camera, camera.width - 1.0)});
    out.reference_row = 0.5 * (horizon + camera.height - 1);
    out.bearing.resize(static_cast<std::size_t>(camera.width));
    for (int u = 0; u < camera.width; ++u) {
        const auto p = camera::pixel_to_floor(camera, Eigen::Vector2d(u, out.reference_row));
        if (!p) throw std::invalid_argument("camera: column sees no floor at the reference row");
        out.bearing[u] = std::atan2(p->y(), p->x());
    }
    return out;
}

RangeScan make_scan(const BeamLayout& layout, const ScanConfig& config, double stamp) {
    RangeScan scan;
    scan.stamp = stamp;
    scan.angle_min = layout.angle_min;
    scan.angle_increment = layout.angle_increment;
    scan.range_min = config.range_min_m;
    scan.range_max = config.range_max_m;
    return scan;
}

// Shared by both range models: limits and +inf / NaN rules of the header.
template <class RangeAndSigma>
RangeScan to_scan(const segment::Boundary& boundary, const BeamLayout& layout,
                  const ScanConfig& config, double stamp, RangeAndSigma&& range_and_sigma) {
    config.validate();
    if (boundary.columns.size() != layout.columns.size() ||
        boundary.rows.size() != boundary.columns.size() ||
        (!boundary.edge_rows.empty() && boundary.edge_rows.size() != boundary.rows.size())) {
        throw std::invalid_argument(
            "boundary_to_scan: the boundary does not have one row per beam");
    }
    // Ranges from where the edges lie, to a fraction of a row (segment::Boundary::edge_rows).
    const std::vector<float>& rows =
        boundary.edge_rows.empty() ? boundary.rows : boundary.edge_rows;
    RangeScan scan = make_scan(layout, config, stamp);
    const std::size_t n = boundary.size();
    scan.ranges.assign(n, kInf);
    scan.sigmas.assign(n, kNaN);
    for (std::size_t i = 0; i < n; ++i) {
        const float row = rows[i];
        if (std::isnan(row)) continue;  // floor to the top of the search region: free
        const auto [range, sigma] = range_and_sigma(boundary.columns[i], row);
        if (!std::isfinite(range) || range > config.range_max_m) continue;
        if (range < config.range_min_m) {
            scan.ranges[i] = kNaN;
            continue;
        }
        scan.ranges[i] = static_cast<float>(range);
        scan.sigmas[i] = static_cast<float>(sigma);
    }
    return scan;
}

}  // namespace

void ScanConfig::validate() const {
    if (!(range_min_m >= 0.0)) throw std::invalid_argument("scan.range_min_m must be >= 0");
    if (!(range_max_m > range_min_m) || !std::isfinite(range_max_m)) {
        throw std::invalid_argument("scan.range_max_m must be finite and > range_min_m");
    }
    if (!(boundary_sigma_px >= 0.0)) {
        throw std::invalid_argument("scan.boundary_sigma_px must be >= 0");
    }
}

BeamLayout beam_columns(const CameraModel& camera, int beam_count, int patch_size_px) {
    (void)patch_size_px;  // patches are clamped inside the image by the search
    const ColumnBearings cb = column_bearings(camera);
    // ROS / CARMEN order: beam 0 is the rightmost column (most negative bearing), bearings grow
    // counter-clockwise, so the columns run from right to left.
    std::vector<int> ends = segment::evenly_spaced_columns(camera.width, beam_count);
    std::reverse(ends.begin(), ends.end());
    const std::size_t n = ends.size();
    BeamLayout layout;
    layout.reference_row = cb.reference_row;
    layout.horizon_row = cb.horizon_row;
    layout.angle_min = cb.bearing[ends.front()];
    layout.angle_increment =
        n > 1 ? (cb.bearing[ends.back()] - cb.bearing[ends.front()]) / static_cast<double>(n - 1)
              : 0.0;
    layout.columns.resize(n);
    // Bearings grow from right to left; walk both in step to find the nearest column.
    int u = ends.front();
    for (std::size_t i = 0; i < n; ++i) {
        const double target = layout.angle_min + static_cast<double>(i) * layout.angle_increment;
        while (u - 1 >= ends.back() &&
               std::abs(cb.bearing[u - 1] - target) <= std::abs(cb.bearing[u] - target)) {
            --u;
        }
        layout.columns[i] = u;
    }
    return layout;
}

double boundary_range(const CameraModel& camera, double column, double row) {
    // The boundary row is the first non-floor pixel: the obstacle's foot is its lower edge.
    const auto p = camera::pixel_to_floor(camera, Eigen::Vector2d(column, row + 0.5));
    return p ? p->norm() : std::numeric_limits<double>::infinity();
}

RangeScan boundary_to_scan(const segment::Boundary& boundary, const BeamLayout& layout,
                           const CameraModel& camera, const ScanConfig& config, double stamp) {
    // PixelLaser 2.5 through the camera model: inverse perspective mapping of the foot.
    return to_scan(boundary, layout, config, stamp, [&](int column, float row) {
        const double range = boundary_range(camera, column, row);
        const double sigma = std::isfinite(range) ? camera::range_sigma_for_pixel_error(
                                                        camera, Eigen::Vector2d(column, row + 0.5),
                                                        config.boundary_sigma_px)
                                                  : std::numeric_limits<double>::quiet_NaN();
        return std::pair<double, double>(range, sigma);
    });
}

RangeScan boundary_to_scan(const segment::Boundary& boundary, const BeamLayout& layout,
                           const camera::RowRangeFit& fit, const ScanConfig& config, double stamp) {
    if (!fit.ok) throw std::invalid_argument("boundary_to_scan: the row-range fit is not ok");
    // PixelLaser 2.5: D = m / (row - horizon) + b; dD/drow = -m / (row - horizon)^2.
    return to_scan(boundary, layout, config, stamp, [&](int /*column*/, float row) {
        const double v = row + 0.5;
        const double range = camera::range_from_row(fit, v);
        const double dv = v - fit.horizon_row;
        const double sigma = std::abs(fit.m) / (dv * dv) * config.boundary_sigma_px;
        return std::pair<double, double>(range, sigma);
    });
}

RangeScan boundary_to_scan(const segment::Boundary& boundary, const CameraModel& camera,
                           const ScanConfig& config) {
    if (boundary.columns.empty()) throw std::invalid_argument("boundary_to_scan: no columns");
    const ColumnBearings cb = column_bearings(camera);
    BeamLayout layout;
    layout.reference_row = cb.reference_row;
    layout.horizon_row = cb.horizon_row;
    layout.columns = boundary.columns;
    for (const int c : layout.columns) {
        if (c < 0 || c >= camera.width) {
            throw std::invalid_argument("boundary_to_scan: column outside the image");
        }
    }
    const std::size_t n = layout.columns.size();
    layout.angle_min = cb.bearing[layout.columns.front()];
    layout.angle_increment =
        n > 1 ? (cb.bearing[layout.columns.back()] - layout.angle_min) / static_cast<double>(n - 1)
              : 0.0;
    return boundary_to_scan(boundary, layout, camera, config);
}

}  // namespace monoscan::scan
