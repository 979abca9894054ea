#pragma once
// The floor plane seen by a depth camera, and the camera mounting it implies (Visual SLAM with
// cheap cameras 3: the camera's height and tilt above the floor fix the inverse perspective
// mapping). The plane is found by RANSAC with a fixed seed among the depth points, chosen as the
// floor by its normal (roughly the camera's "up", i.e. -y of the optical frame for a level
// camera, tilted by at most `max_tilt_deg`) and by lying below the camera, then refined by least
// squares on its inliers. Among several such planes the floor is the largest, or a lower plane
// parallel to it (the floor seen beyond a table top).
//
// Depth images are CV_16U with metres = value * depth_scale_m (TUM: 1/5000, millimetres: 1/1000),
// 0 = no reading. Pixels are back-projected with the intrinsics and distortion of the camera
// model (its mounting is ignored by fit_floor_plane).

#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/camera_model.hpp"
#include "core/mask.hpp"

namespace monoscan::camera {

struct FloorFitConfig {
    double min_depth_m = 0.2;        ///< readings nearer than this are ignored
    double max_depth_m = 8.0;        ///< readings farther than this are ignored
    int stride_px = 2;               ///< use every stride-th pixel in rows and columns
    int ransac_iterations = 1000;    ///< floor-like plane hypotheses per candidate plane
    int ransac_score_points = 4000;  ///< hypotheses are scored on this many random points
    /// Point-to-plane distance of an inlier up to noise_reference_depth_m; beyond, it grows
    /// with depth squared (as a depth sensor's noise does).
    double inlier_threshold_m = 0.02;
    double noise_reference_depth_m = 2.0;
    double max_tilt_deg = 45.0;         ///< floor normal within this angle of the level "up"
    double min_camera_height_m = 0.05;  ///< the camera must be at least this far above the plane
    int min_inliers = 200;              ///< fewer floor inliers than this: no floor
    int max_candidate_planes = 4;       ///< floor-like planes extracted, largest first
    /// A lower plane within this angle of the largest one is a floor below a table top ...
    double parallel_tolerance_deg = 5.0;
    /// ... if it has at least this fraction of the largest plane's inliers.
    double lower_plane_min_support = 0.1;
    std::uint64_t seed = 1;  ///< RANSAC sampling seed (deterministic results)

    /// Throws std::invalid_argument naming the field when a value is impossible.
    void validate() const;
};

enum class FloorFitStatus {
    kOk,
    kTooFewPoints,  ///< not enough valid depth readings to fit any plane
    kNoFloor,       ///< planes were found, but none looks like a floor below the camera
};

struct FloorPlaneFit {
    FloorFitStatus status = FloorFitStatus::kNoFloor;
    std::string reason;  ///< why there is no floor (empty when ok)
    /// Plane in the camera (optical) frame: normal_camera . p + offset_m = 0 for floor points.
    /// The unit normal points up, from the floor toward the camera, so offset_m is the camera's
    /// height above the floor.
    Eigen::Vector3d normal_camera = Eigen::Vector3d(0, -1, 0);
    double offset_m = 0.0;
    int inliers = 0;      ///< depth points within inlier_threshold_m of the refined plane
    int points_used = 0;  ///< valid depth points considered
    double rms_m = 0.0;   ///< rms point-to-plane distance of the inliers
    /// The mounting the plane implies: height, pitch and roll; yaw, x and y are copied from
    /// the input camera model (a floor plane cannot tell them).
    CameraMounting mounting;

    bool ok() const { return status == FloorFitStatus::kOk; }
};

/// Fits the floor plane to a depth image (see the file comment). Throws std::invalid_argument
/// when the depth image is not CV_16U single-channel, its size differs from the camera model's,
/// or depth_scale_m is not positive.
FloorPlaneFit fit_floor_plane(const cv::Mat& depth, double depth_scale_m,
                              const CameraModel& intrinsics, const FloorFitConfig& cfg = {});

/// Labels each pixel of a depth image by the height of its 3-D point above the floor of the
/// camera's mounting: 255 (traversable) within tolerance_m of the floor, 0 (obstacle) above it,
/// 128 (unknown) where there is no depth reading or the point lies more than tolerance_m below
/// the floor (a reflection or a step down: not safe to call either way). Same size as `depth`.
Mask floor_mask_from_depth(const cv::Mat& depth, double depth_scale_m,
                           const CameraModel& camera_with_mounting, double tolerance_m);

/// The mounting (height, pitch, roll) of a camera above a floor plane given in its optical
/// frame (unit normal pointing up, offset = height); yaw, x, y are taken from `base`.
CameraMounting mounting_from_floor_plane(const Eigen::Vector3d& normal_camera, double offset_m,
                                         const CameraMounting& base = {});

}  // namespace monoscan::camera
