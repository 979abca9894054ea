#include "selfsup/image_labels.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "camera/floor_from_depth.hpp"

namespace monoscan::selfsup {

void ProjectionConfig::validate() const {
    if (fill_radius_cells < 0 || fill_radius_cells > 50)
        throw std::invalid_argument("fill_radius_cells must be in [0, 50]");
    if (!(max_range_m > 0.0 && max_range_m <= 100.0))
        throw std::invalid_argument("max_range_m must be in (0, 100] m");
    if (depth_stride_px < 1 || depth_stride_px > 64)
        throw std::invalid_argument("depth_stride_px must be in [1, 64]");
}

namespace {

/// Cell labels with the empty cells near floor (and away from obstacles) filled as floor.
std::vector<std::uint8_t> filled_labels(const GroundGrid& g, int radius) {
    if (radius == 0) return g.label;
    cv::Mat floor(g.rows, g.cols, CV_8U), obstacle(g.rows, g.cols, CV_8U);
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
            const std::uint8_t l = g.label[static_cast<std::size_t>(r * g.cols + c)];
            floor.at<std::uint8_t>(r, c) = l == kCellTraversable ? 255 : 0;
            obstacle.at<std::uint8_t>(r, c) = l == kCellObstacle ? 255 : 0;
        }
    const cv::Mat kernel = cv::Mat::ones(2 * radius + 1, 2 * radius + 1, CV_8U);
    cv::dilate(floor, floor, kernel);
    cv::dilate(obstacle, obstacle, kernel);
    std::vector<std::uint8_t> out = g.label;
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
            auto& l = out[static_cast<std::size_t>(r * g.cols + c)];
            if (l == kCellUnknown && floor.at<std::uint8_t>(r, c) &&
                !obstacle.at<std::uint8_t>(r, c))
                l = kCellTraversable;
        }
    return out;
}

}  // namespace

ImageLabels labels_from_points(const std::vector<Eigen::Vector3f>& points_robot,
                               const CameraModel& camera, const GroundLabelConfig& ground_cfg,
                               const ProjectionConfig& cfg) {
    cfg.validate();
    camera.validate();
    ImageLabels out;
    out.ground = label_ground(points_robot, ground_cfg);
    out.mask = Mask(camera.width, camera.height, Mask::kUnknown);
    if (!out.ground.ok()) return out;
    const GroundGrid& g = out.ground.grid;
    const std::vector<std::uint8_t> labels = filled_labels(g, cfg.fill_radius_cells);
    const Eigen::Isometry3d T_robot_camera = camera.T_robot_camera();
    const Eigen::Vector3d o = T_robot_camera.translation();
    const double h0 = out.ground.height_above(o);
    const double step_m = 0.5 * g.cell_size_m;
    for (int v = 0; v < camera.height; ++v)
        for (int u = 0; u < camera.width; ++u) {
            const Eigen::Vector3d d = T_robot_camera.linear() * camera.ray({u, v});
            const double dxy = std::hypot(d.x(), d.y());
            const double dh = out.ground.normal.dot(d);  // height change per unit of d
            if (dxy < 1e-9) continue;
            // March the ray over the floor in half-cell steps of its xy footprint.
            std::uint8_t label = Mask::kUnknown;
            for (double s = step_m; s <= cfg.max_range_m; s += step_m) {
                const double t = s / dxy;
                const Eigen::Vector3d p = o + t * d;
                const double h = h0 + t * dh;
                const int c = g.cell_index(p.x(), p.y());
                if (c < 0) break;
                const auto uc = static_cast<std::size_t>(c);
                // Maier et al. IV-A/B.1: the ray meets an obstacle cell below its top ...
                if (g.label[uc] == kCellObstacle && h <= g.top_m[uc]) {
                    label = Mask::kObstacle;
                    break;
                }
                // ... or reaches the ground plane, where the cell's label holds.
                if (h <= 0.0) {
                    if (labels[uc] == kCellTraversable) label = Mask::kTraversable;
                    if (labels[uc] == kCellObstacle) label = Mask::kObstacle;
                    break;
                }
            }
            out.mask.at(v, u) = label;
        }
    return out;
}

std::vector<Eigen::Vector3f> depth_points(const cv::Mat& depth, double depth_scale_m,
                                          const CameraModel& camera, int stride_px) {
    if (depth.type() != CV_16UC1) throw std::invalid_argument("depth image must be CV_16UC1");
    if (depth.cols != camera.width || depth.rows != camera.height)
        throw std::invalid_argument("depth image size differs from the camera's");
    if (!(depth_scale_m > 0.0)) throw std::invalid_argument("depth_scale_m must be positive");
    if (stride_px < 1) throw std::invalid_argument("stride_px must be >= 1");
    const Eigen::Isometry3d T_robot_camera = camera.T_robot_camera();
    std::vector<Eigen::Vector3f> points;
    for (int v = 0; v < depth.rows; v += stride_px) {
        const auto* row = depth.ptr<std::uint16_t>(v);
        for (int u = 0; u < depth.cols; u += stride_px) {
            if (row[u] == 0) continue;
            const Eigen::Vector3d p = camera.ray({u, v}) * (row[u] * depth_scale_m);
            points.push_back((T_robot_camera * p).cast<float>());
        }
    }
    return points;
}

ImageLabels labels_from_depth(const cv::Mat& depth, double depth_scale_m, const CameraModel& camera,
                              const GroundLabelConfig& ground_cfg, const ProjectionConfig& cfg) {
    cfg.validate();
    ImageLabels out;
    out.ground =
        label_ground(depth_points(depth, depth_scale_m, camera, cfg.depth_stride_px), ground_cfg);
    out.mask = Mask(camera.width, camera.height, Mask::kUnknown);
    if (!out.ground.ok()) return out;
    // The plane in the camera frame gives the mounting it implies; then each pixel's point is
    // labelled by its height above that plane (within the step height: floor).
    const Eigen::Isometry3d T_robot_camera = camera.T_robot_camera();
    const Eigen::Vector3d n_camera = T_robot_camera.linear().transpose() * out.ground.normal;
    const double offset_camera = out.ground.height_above(T_robot_camera.translation());
    CameraModel fitted = camera;
    fitted.mounting = camera::mounting_from_floor_plane(n_camera, offset_camera, camera.mounting);
    out.mask =
        camera::floor_mask_from_depth(depth, depth_scale_m, fitted, ground_cfg.step_height_m);
    return out;
}

std::pair<long, long> label_counts(const Mask& mask) {
    long t = 0, o = 0;
    for (const std::uint8_t v : mask.data) {
        t += v == Mask::kTraversable;
        o += v == Mask::kObstacle;
    }
    return {t, o};
}

}  // namespace monoscan::selfsup
