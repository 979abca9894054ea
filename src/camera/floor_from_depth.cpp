#include "camera/floor_from_depth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

namespace monoscan::camera {
namespace {

struct Plane {
    Eigen::Vector3d normal = Eigen::Vector3d(0, -1, 0);  // unit, toward the camera
    double offset = 0.0;                                 // normal . p + offset = 0
    double distance(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
};

void check_depth(const cv::Mat& depth, double depth_scale_m, const CameraModel& camera) {
    if (depth.empty() || depth.type() != CV_16UC1)
        throw std::invalid_argument("depth image must be single-channel 16-bit (CV_16U)");
    if (depth.cols != camera.width || depth.rows != camera.height)
        throw std::invalid_argument("depth image is " + std::to_string(depth.cols) + "x" +
                                    std::to_string(depth.rows) + " but the camera model is " +
                                    std::to_string(camera.width) + "x" +
                                    std::to_string(camera.height));
    if (!(depth_scale_m > 0.0) || !std::isfinite(depth_scale_m))
        throw std::invalid_argument("depth_scale_m must be a positive number");
}

// The weighted least-squares plane through points[idx] (weights 1 / scale^2; smallest
// principal axis of the weighted scatter), oriented so that the camera centre (the origin)
// lies on its positive side.
Plane fit_plane_least_squares(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<double>& scale,
                              const std::vector<std::size_t>& idx) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double total = 0.0;
    for (std::size_t i : idx) {
        const double w = 1.0 / (scale[i] * scale[i]);
        centroid += w * points[i], total += w;
    }
    centroid /= total;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (std::size_t i : idx) {
        const Eigen::Vector3d d = points[i] - centroid;
        scatter += d * d.transpose() / (scale[i] * scale[i]);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    Plane plane;
    plane.normal = eig.eigenvectors().col(0).normalized();
    plane.offset = -plane.normal.dot(centroid);
    if (plane.offset < 0) plane.normal = -plane.normal, plane.offset = -plane.offset;
    return plane;
}

// Floor-like: normal within max_tilt of the level camera's up (-y optical) and the camera at
// least min_height above it.
bool floor_like(const Plane& plane, double cos_max_tilt, double min_height) {
    return -plane.normal.y() >= cos_max_tilt && plane.offset >= min_height;
}

}  // namespace

void FloorFitConfig::validate() const {
    auto require = [](bool ok, const char* field) {
        if (!ok) throw std::invalid_argument(std::string("FloorFitConfig: invalid ") + field);
    };
    require(min_depth_m >= 0.0 && std::isfinite(min_depth_m), "min_depth_m");
    require(max_depth_m > min_depth_m && std::isfinite(max_depth_m), "max_depth_m");
    require(stride_px >= 1, "stride_px");
    require(ransac_iterations >= 1, "ransac_iterations");
    require(ransac_score_points >= 100, "ransac_score_points");
    require(noise_reference_depth_m > 0.0 && std::isfinite(noise_reference_depth_m),
            "noise_reference_depth_m");
    require(inlier_threshold_m > 0.0 && std::isfinite(inlier_threshold_m), "inlier_threshold_m");
    require(max_tilt_deg > 0.0 && max_tilt_deg < 90.0, "max_tilt_deg");
    require(min_camera_height_m >= 0.0 && std::isfinite(min_camera_height_m),
            "min_camera_height_m");
    require(min_inliers >= 3, "min_inliers");
    require(max_candidate_planes >= 1, "max_candidate_planes");
    require(parallel_tolerance_deg > 0.0 && parallel_tolerance_deg < 90.0,
            "parallel_tolerance_deg");
    require(lower_plane_min_support > 0.0 && lower_plane_min_support <= 1.0,
            "lower_plane_min_support");
}

CameraMounting mounting_from_floor_plane(const Eigen::Vector3d& normal_camera, double offset_m,
                                         const CameraMounting& base) {
    // The robot's up in the optical frame is R_camera_robot * e_z =
    // (-sin(roll) cos(pitch), -cos(roll) cos(pitch), -sin(pitch)) for the mounting convention of
    // core/camera_model.hpp; invert it for pitch and roll.
    const Eigen::Vector3d n = normal_camera.normalized();
    CameraMounting mounting = base;
    mounting.height_m = offset_m;
    mounting.pitch_rad = std::asin(std::clamp(-n.z(), -1.0, 1.0));
    mounting.roll_rad = std::atan2(-n.x(), -n.y());
    return mounting;
}

FloorPlaneFit fit_floor_plane(const cv::Mat& depth, double depth_scale_m,
                              const CameraModel& intrinsics, const FloorFitConfig& cfg) {
    check_depth(depth, depth_scale_m, intrinsics);
    cfg.validate();
    FloorPlaneFit result;
    result.mounting = intrinsics.mounting;

    // Depth points and their noise scale: a structured-light or stereo sensor's depth error
    // grows with depth squared, so beyond noise_reference_depth_m the inlier band widens and the
    // least-squares weight falls accordingly.
    std::vector<Eigen::Vector3d> points;
    std::vector<double> scale;
    for (int v = 0; v < depth.rows; v += cfg.stride_px) {
        const auto* row = depth.ptr<std::uint16_t>(v);
        for (int u = 0; u < depth.cols; u += cfg.stride_px) {
            const double z = row[u] * depth_scale_m;
            if (row[u] == 0 || z < cfg.min_depth_m || z > cfg.max_depth_m) continue;
            points.push_back(intrinsics.ray({u, v}) * z);
            const double q = z / cfg.noise_reference_depth_m;
            scale.push_back(std::max(1.0, q * q));
        }
    }
    result.points_used = static_cast<int>(points.size());
    if (result.points_used < cfg.min_inliers) {
        result.status = FloorFitStatus::kTooFewPoints;
        result.reason = "only " + std::to_string(points.size()) +
                        " valid depth readings within range (need " +
                        std::to_string(cfg.min_inliers) + ")";
        return result;
    }

    const double cos_max_tilt = std::cos(cfg.max_tilt_deg * std::numbers::pi / 180.0);
    std::mt19937_64 rng(cfg.seed);
    std::vector<bool> taken(points.size(), false);  // inliers of planes already extracted
    std::vector<Plane> floors;
    std::vector<std::vector<std::size_t>> floor_inliers;
    auto is_inlier = [&](const Plane& plane, std::size_t i) {
        return !taken[i] &&
               std::abs(plane.distance(points[i])) <= cfg.inlier_threshold_m * scale[i];
    };

    // Sequential RANSAC over floor-like hypotheses only: a wall or a desk front never wins, and
    // each extracted plane's inliers are removed before the next search (a desk top and the
    // floor are both floor-like; see the choice below). Hypotheses are scored on a random
    // subset of the free points; the winner is refined on all of them.
    for (int k = 0; k < cfg.max_candidate_planes; ++k) {
        std::vector<std::size_t> free;
        for (std::size_t i = 0; i < points.size(); ++i)
            if (!taken[i]) free.push_back(i);
        if (free.size() < static_cast<std::size_t>(cfg.min_inliers)) break;
        std::vector<std::size_t> subset = free;
        std::shuffle(subset.begin(), subset.end(), rng);
        subset.resize(std::min<std::size_t>(subset.size(), cfg.ransac_score_points));
        std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);

        Plane best;
        int best_count = 0;
        int hypotheses = 0;
        for (int draw = 0; draw < 50 * cfg.ransac_iterations && hypotheses < cfg.ransac_iterations;
             ++draw) {
            const Eigen::Vector3d& a = points[free[pick(rng)]];
            const Eigen::Vector3d& b = points[free[pick(rng)]];
            const Eigen::Vector3d& c = points[free[pick(rng)]];
            const Eigen::Vector3d cross = (b - a).cross(c - a);
            if (cross.norm() < 1e-9) continue;
            Plane h;
            h.normal = cross.normalized();
            h.offset = -h.normal.dot(a);
            if (h.offset < 0) h.normal = -h.normal, h.offset = -h.offset;
            if (!floor_like(h, cos_max_tilt, cfg.min_camera_height_m)) continue;
            ++hypotheses;
            int count = 0;
            for (std::size_t i : subset) count += is_inlier(h, i);
            if (count > best_count) best = h, best_count = count;
        }
        if (best_count == 0) break;
        // Weighted least-squares refinement, re-selecting the inliers with the refined plane.
        Plane plane = best;
        std::vector<std::size_t> in;
        for (int refine = 0; refine < 5; ++refine) {
            in.clear();
            for (std::size_t i : free)
                if (is_inlier(plane, i)) in.push_back(i);
            if (in.size() < 3) break;
            plane = fit_plane_least_squares(points, scale, in);
        }
        in.clear();
        for (std::size_t i : free)
            if (is_inlier(plane, i)) in.push_back(i);
        for (std::size_t i : in) taken[i] = true;
        if (in.size() < static_cast<std::size_t>(cfg.min_inliers) ||
            !floor_like(plane, cos_max_tilt, cfg.min_camera_height_m))
            continue;
        floors.push_back(plane);
        floor_inliers.push_back(std::move(in));
    }

    if (floors.empty()) {
        result.status = FloorFitStatus::kNoFloor;
        result.reason = "no plane with at least " + std::to_string(cfg.min_inliers) +
                        " points lies below the camera with its normal within " +
                        std::to_string(static_cast<int>(cfg.max_tilt_deg)) + " degrees of vertical";
        return result;
    }
    // The floor is the best-supported floor-like plane, unless a plane parallel to it lies
    // lower with a fair share of its support: a table top seen from above can outnumber the
    // floor, but it is never below it. (Non-parallel candidates found after the first are
    // usually planes cutting through a floor-wall corner.)
    std::size_t chosen = 0;
    const double cos_parallel = std::cos(cfg.parallel_tolerance_deg * std::numbers::pi / 180.0);
    for (std::size_t i = 1; i < floors.size(); ++i)
        if (floors[i].normal.dot(floors[0].normal) >= cos_parallel &&
            floors[i].offset > floors[chosen].offset + cfg.inlier_threshold_m &&
            static_cast<double>(floor_inliers[i].size()) >=
                cfg.lower_plane_min_support * static_cast<double>(floor_inliers[0].size()))
            chosen = i;
    const Plane& floor = floors[chosen];
    double sum = 0.0;
    for (std::size_t i : floor_inliers[chosen])
        sum += floor.distance(points[i]) * floor.distance(points[i]);

    result.status = FloorFitStatus::kOk;
    result.normal_camera = floor.normal;
    result.offset_m = floor.offset;
    result.inliers = static_cast<int>(floor_inliers[chosen].size());
    result.rms_m = std::sqrt(sum / result.inliers);
    result.mounting = mounting_from_floor_plane(floor.normal, floor.offset, intrinsics.mounting);
    return result;
}

Mask floor_mask_from_depth(const cv::Mat& depth, double depth_scale_m,
                           const CameraModel& camera_with_mounting, double tolerance_m) {
    check_depth(depth, depth_scale_m, camera_with_mounting);
    if (!(tolerance_m > 0.0)) throw std::invalid_argument("tolerance_m must be positive");
    const Eigen::Isometry3d T_robot_camera = camera_with_mounting.T_robot_camera();
    // Only the height of a point matters: z_robot = r3 . p_camera + t_z.
    const Eigen::Vector3d r3 = T_robot_camera.linear().row(2).transpose();
    const double tz = T_robot_camera.translation().z();
    Mask mask(depth.cols, depth.rows, Mask::kUnknown);
    for (int v = 0; v < depth.rows; ++v) {
        const auto* row = depth.ptr<std::uint16_t>(v);
        for (int u = 0; u < depth.cols; ++u) {
            if (row[u] == 0) continue;
            const Eigen::Vector3d p = camera_with_mounting.ray({u, v}) * (row[u] * depth_scale_m);
            const double z = r3.dot(p) + tz;
            if (std::abs(z) <= tolerance_m)
                mask.at(v, u) = Mask::kTraversable;
            else if (z > tolerance_m)
                mask.at(v, u) = Mask::kObstacle;
        }
    }
    return mask;
}

}  // namespace monoscan::camera
