#include "segment/wall_segments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "camera/floor_projection.hpp"
#include "core/config_check.hpp"

namespace monoscan::segment {

namespace {
constexpr const char* kWallPrefix = "WallConfig.";

// Indices into `curve` of the Douglas-Peucker vertices (which are points of the curve, in
// order; for a closed curve the polygon may start anywhere).
template <typename P>
std::vector<std::size_t> vertex_indices(const std::vector<P>& curve, const std::vector<P>& poly) {
    std::vector<std::size_t> idx;
    std::size_t at = 0;
    const std::size_t n = curve.size();
    for (const P& v : poly) {
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = (at + k) % n;
            if (curve[i] == v) {
                idx.push_back(i);
                at = i;
                break;
            }
        }
    }
    return idx;
}

bool long_enough(const WallSegment& s, const WallConfig& c) {
    return s.points >= c.min_points && s.length() >= c.min_length_m;
}
}  // namespace

double WallSegment::angle() const { return std::atan2(b.y() - a.y(), b.x() - a.x()); }

void WallConfig::validate() const {
    using config_check::positive;
    using config_check::require;
    require(positive(epsilon_px), kWallPrefix, "epsilon_px", "must be > 0");
    require(config_check::non_negative(min_length_m), kWallPrefix, "min_length_m", "must be >= 0");
    require(positive(max_range_m), kWallPrefix, "max_range_m", "must be > 0");
    require(min_view_angle_deg >= 0 && min_view_angle_deg < 90, kWallPrefix, "min_view_angle_deg",
            "must be in [0, 90)");
    require(border_px >= 0, kWallPrefix, "border_px", "must be >= 0");
    require(positive(scan_epsilon_m), kWallPrefix, "scan_epsilon_m", "must be > 0");
    require(positive(scan_gap_m), kWallPrefix, "scan_gap_m", "must be > 0");
    require(min_points >= 2, kWallPrefix, "min_points", "must be >= 2");
}

WallSegment fit_wall(const std::vector<Eigen::Vector2d>& points) {
    WallSegment s;
    s.points = static_cast<int>(points.size());
    if (points.empty()) return s;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const Eigen::Vector2d dir = eig.eigenvectors().col(1);  // largest eigenvalue
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : points) {
        const double t = dir.dot(p - mean);
        lo = std::min(lo, t);
        hi = std::max(hi, t);
    }
    // Keep the direction of the points' order (first -> last), for readable output.
    const bool flip = dir.dot(points.back() - points.front()) < 0;
    s.a = mean + (flip ? hi : lo) * dir;
    s.b = mean + (flip ? lo : hi) * dir;
    return s;
}

WallResult walls_from_contour(const std::vector<cv::Point>& contour, const CameraModel& camera,
                              const std::vector<std::uint8_t>& column_unknown,
                              const WallConfig& config) {
    config.validate();
    WallResult r;
    if (contour.size() < 3) {
        r.status = WallStatus::kContourTooShort;
        return r;
    }
    // 5.2 step 2: Douglas-Peucker on the floor contour.
    std::vector<cv::Point> poly;
    cv::approxPolyDP(contour, poly, config.epsilon_px, true);
    const std::vector<std::size_t> idx = vertex_indices(contour, poly);
    r.polygon_edges = static_cast<int>(idx.size());
    if (idx.size() < 2) return r;
    const double min_view = config.min_view_angle_deg * std::numbers::pi / 180.0;
    const std::size_t n = contour.size();
    auto usable = [&](const cv::Point& p) {
        if (p.x <= config.border_px || p.x >= camera.width - 1 - config.border_px ||
            p.y >= camera.height - 1 - config.border_px)
            return false;
        return column_unknown.empty() || !column_unknown[static_cast<std::size_t>(p.x)];
    };
    std::vector<Eigen::Vector2d> floor_points;
    for (std::size_t e = 0; e < idx.size(); ++e) {
        const std::size_t from = idx[e], to = idx[(e + 1) % idx.size()];
        const std::size_t count = (to + n - from) % n + 1;
        floor_points.clear();
        std::size_t unusable = 0;
        for (std::size_t k = 0; k < count; ++k) {
            const cv::Point& p = contour[(from + k) % n];
            if (!usable(p)) {
                ++unusable;
                continue;
            }
            // A contour pixel is the top floor pixel: the wall's foot is its upper edge.
            const auto f = camera::pixel_to_floor(camera, {p.x, p.y - 0.5});
            if (f && f->norm() <= config.max_range_m) floor_points.push_back(*f);
        }
        // An edge mostly along the border or in unknown columns is not a wall.
        if (2 * unusable > count) continue;
        // 5.2 step 3: keep edges longer than the threshold in metres.
        const WallSegment s = fit_wall(floor_points);
        if (!long_enough(s, config)) continue;
        const Eigen::Vector2d mid = 0.5 * (s.a + s.b), dir = (s.b - s.a).normalized();
        const double along_ray = std::abs(dir.dot(mid.normalized()));
        if (std::acos(std::min(1.0, along_ray)) < min_view) continue;
        r.segments.push_back(s);
    }
    return r;
}

WallResult walls_from_scan(const RangeScan& scan, const WallConfig& config) {
    config.validate();
    WallResult r;
    // Runs of consecutive hits, split at misses and gaps.
    std::vector<std::vector<cv::Point2f>> runs(1);
    int hits = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (!scan.is_hit(i)) {
            if (!runs.back().empty()) runs.emplace_back();
            continue;
        }
        const double a = scan.angle(i), d = scan.ranges[i];
        const cv::Point2f p(static_cast<float>(d * std::cos(a)),
                            static_cast<float>(d * std::sin(a)));
        if (!runs.back().empty() && cv::norm(p - runs.back().back()) > config.scan_gap_m)
            runs.emplace_back();
        runs.back().push_back(p);
        ++hits;
    }
    if (hits < 3) {
        r.status = WallStatus::kContourTooShort;
        return r;
    }
    std::vector<Eigen::Vector2d> pts;
    for (const auto& run : runs) {
        if (static_cast<int>(run.size()) < config.min_points) continue;
        std::vector<cv::Point2f> poly;
        cv::approxPolyDP(run, poly, config.scan_epsilon_m, false);
        const std::vector<std::size_t> idx = vertex_indices(run, poly);
        for (std::size_t e = 0; e + 1 < idx.size(); ++e) {
            ++r.polygon_edges;
            pts.clear();
            for (std::size_t k = idx[e]; k <= idx[e + 1]; ++k) pts.emplace_back(run[k].x, run[k].y);
            const WallSegment s = fit_wall(pts);
            if (long_enough(s, config)) r.segments.push_back(s);
        }
    }
    return r;
}

}  // namespace monoscan::segment
