#include "camera/ipm.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "camera/floor_projection.hpp"
#include "camera/range_model.hpp"
#include "core/units.hpp"

namespace monoscan::camera {
namespace {

// Floor length covered by the pixel at (column, row) along the column: the range difference
// between its upper and lower edges (+inf when the upper edge is at or above the horizon).
double footprint(const CameraModel& camera, double column, double row) {
    const double upper = floor_range(camera, {column, row - 0.5});
    const double lower = floor_range(camera, {column, row + 0.5});
    if (!std::isfinite(upper) || !std::isfinite(lower)) return kInf;
    return std::abs(upper - lower);
}

}  // namespace

std::optional<double> horizon_row(const CameraModel& camera, double column) {
    // The horizon is where the pixel's ray runs parallel to the floor: z_robot(ray) = 0.
    const Eigen::Vector3d r3 = camera.T_robot_camera().linear().row(2).transpose();
    auto g = [&](double v) { return r3.dot(camera.ray({column, v})); };
    // Pinhole start: the principal column's horizon for the pitch alone.
    double v = camera.cy - camera.fy * std::tan(camera.mounting.pitch_rad);
    const double limit = 10.0 * (camera.width + camera.height);
    for (int it = 0; it < 60; ++it) {
        if (!std::isfinite(v) || std::abs(v) > limit) return std::nullopt;
        const double gv = g(v);
        const double slope = (g(v + 1e-3) - g(v - 1e-3)) / 2e-3;
        if (!(std::abs(slope) > 1e-12)) return std::nullopt;
        const double step = gv / slope;
        v -= step;
        if (std::abs(step) < 1e-9) return std::abs(g(v)) < 1e-9 ? std::optional(v) : std::nullopt;
    }
    return std::nullopt;
}

std::vector<RowRange> range_table(const CameraModel& camera, double column, double sigma_px,
                                  int step) {
    if (step < 1) throw std::invalid_argument("range_table: step must be >= 1");
    std::vector<RowRange> table;
    for (int row = camera.height - 1; row >= 0; row -= step) {
        RowRange r;
        r.row = row;
        r.range_m = floor_range(camera, {column, row});
        if (!std::isfinite(r.range_m)) break;  // at or above the horizon: no floor
        r.sigma_m = range_sigma_for_pixel_error(camera, {column, row}, sigma_px);
        r.footprint_m = footprint(camera, column, row);
        table.push_back(r);
    }
    return table;
}

std::optional<double> cutoff_range(const CameraModel& camera, double column, double cell_m) {
    if (!(cell_m > 0.0)) throw std::invalid_argument("cutoff_range: cell_m must be positive");
    // Visual SLAM with cheap cameras 3: beyond the range where one pixel spans more than a
    // grid cell, a floor point cannot be placed in the right cell. The footprint grows toward
    // the horizon, so bisect between the bottom row and the top of the visible floor.
    double near_row = camera.height - 0.5;  // lower edge of the bottom row's pixel
    if (!(footprint(camera, column, near_row) <= cell_m)) return std::nullopt;
    double far_row = -0.5;
    if (const auto h = horizon_row(camera, column); h && *h > far_row) far_row = *h + 0.5;
    if (far_row >= near_row) return std::nullopt;
    if (footprint(camera, column, far_row) <= cell_m) return floor_range(camera, {column, far_row});
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (near_row + far_row);
        (footprint(camera, column, mid) <= cell_m ? near_row : far_row) = mid;
    }
    return floor_range(camera, {column, near_row});
}

cv::Matx33d floor_homography(const CameraModel& camera) {
    const Eigen::Isometry3d T_camera_robot = camera.T_robot_camera().inverse();
    const Eigen::Matrix3d R = T_camera_robot.linear();
    const Eigen::Vector3d t = T_camera_robot.translation();
    Eigen::Matrix3d K;
    K << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
    Eigen::Matrix3d M;
    M << R.col(0), R.col(1), t;  // a floor point (x, y, 0) maps to x r1 + y r2 + t
    const Eigen::Matrix3d H = K * M;
    return {H(0, 0), H(0, 1), H(0, 2), H(1, 0), H(1, 1), H(1, 2), H(2, 0), H(2, 1), H(2, 2)};
}

void BirdsEyeConfig::validate() const {
    auto require = [](bool ok, const char* field) {
        if (!ok) throw std::invalid_argument(std::string("birds_eye: invalid ") + field);
    };
    require(metres_per_pixel > 0.0 && std::isfinite(metres_per_pixel), "metres_per_pixel");
    require(std::isfinite(x_min_m) && x_max_m > x_min_m && std::isfinite(x_max_m), "x_max_m");
    require(half_width_m > 0.0 && std::isfinite(half_width_m), "half_width_m");
    require((x_max_m - x_min_m) / metres_per_pixel < 20000 &&
                2 * half_width_m / metres_per_pixel < 20000,
            "metres_per_pixel (view larger than 20000 pixels)");
}

BirdsEyeView::BirdsEyeView(const CameraModel& camera, const BirdsEyeConfig& cfg) : cfg_(cfg) {
    camera.validate();
    cfg.validate();
    const int rows =
        static_cast<int>(std::ceil((cfg.x_max_m - cfg.x_min_m) / cfg.metres_per_pixel));
    const int cols = static_cast<int>(std::ceil(2.0 * cfg.half_width_m / cfg.metres_per_pixel));
    cv::Mat map_x(rows, cols, CV_32FC1), map_y(rows, cols, CV_32FC1);
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const auto px = floor_to_pixel(camera, floor_point(c, r));
            const bool seen = px && px->allFinite();
            map_x.at<float>(r, c) = seen ? static_cast<float>(px->x()) : -1.0f;
            map_y.at<float>(r, c) = seen ? static_cast<float>(px->y()) : -1.0f;
        }
    // Fixed-point maps: the fastest form for cv::remap.
    cv::convertMaps(map_x, map_y, map1_, map2_, CV_16SC2);
}

void BirdsEyeView::apply(const cv::Mat& image, cv::Mat& out) const {
    cv::remap(image, out, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
}

Eigen::Vector2d BirdsEyeView::floor_point(double col, double row) const {
    return {cfg_.x_max_m - (row + 0.5) * cfg_.metres_per_pixel,
            cfg_.half_width_m - (col + 0.5) * cfg_.metres_per_pixel};
}

Eigen::Vector2d BirdsEyeView::pixel_of(const Eigen::Vector2d& p) const {
    return {(cfg_.half_width_m - p.y()) / cfg_.metres_per_pixel - 0.5,
            (cfg_.x_max_m - p.x()) / cfg_.metres_per_pixel - 0.5};
}

cv::Mat floor_coordinates(const CameraModel& camera) {
    camera.validate();
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    cv::Mat out(camera.height, camera.width, CV_32FC2);
    for (int v = 0; v < camera.height; ++v)
        for (int u = 0; u < camera.width; ++u) {
            const auto p = pixel_to_floor(camera, {u, v});
            out.at<cv::Vec2f>(v, u) =
                p ? cv::Vec2f(static_cast<float>(p->x()), static_cast<float>(p->y()))
                  : cv::Vec2f(kNaN, kNaN);
        }
    return out;
}

}  // namespace monoscan::camera
