#pragma once
// Labelled range data projected into the camera image (Maier et al. IV-B.1): per pixel
// traversable (255), obstacle (0) or unknown (128), the dataset's mask convention, so the
// classifiers train on range-sensor labels, hand masks or simulator truth alike.
//
// Sweep points (sparse): every pixel's ray, through the camera model and its mounting, is
// marched over the labelled grid (2.5-D: each cell holds its highest point above the plane).
// The ray is an obstacle pixel where it passes below the top of an obstacle cell, and takes the
// label of the cell where it reaches the ground plane. Cells without points between the sweep
// lines take the traversable label when traversable cells lie within fill_radius_cells and no
// obstacle does (the paper leaves how the sparse labels become per-pixel labels open; filling
// only floor keeps obstacles where points hit them). Everything else stays unknown.
//
// Depth image (dense): every pixel has its own 3-D point, so after the ground plane is found
// from the points (label_ground), each pixel is labelled by its point's height above the plane,
// with camera::floor_mask_from_depth.

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/camera_model.hpp"
#include "core/mask.hpp"
#include "selfsup/ground_labels.hpp"

namespace monoscan::selfsup {

struct ProjectionConfig {
    int fill_radius_cells = 4;  ///< empty cells within this of floor cells count as floor
    double max_range_m = 8.0;   ///< rays are marched this far (floor distance)
    int depth_stride_px = 2;    ///< depth pixels used for the ground plane: every n-th
    void validate() const;      ///< throws std::invalid_argument naming the field
};

struct ImageLabels {
    GroundLabelling ground;  ///< status says whether there is a ground plane
    Mask mask;               ///< all unknown when !ground.ok()
};

/// Labels the pixels of `camera` (with its mounting on the robot) from robot-frame sweep points.
ImageLabels labels_from_points(const std::vector<Eigen::Vector3f>& points_robot,
                               const CameraModel& camera, const GroundLabelConfig& ground_cfg = {},
                               const ProjectionConfig& cfg = {});

/// The robot-frame points of a depth image (CV_16U, metres = value * depth_scale_m, 0 = none),
/// every stride-th pixel. Throws std::invalid_argument on a wrong type or size.
std::vector<Eigen::Vector3f> depth_points(const cv::Mat& depth, double depth_scale_m,
                                          const CameraModel& camera, int stride_px);

/// Labels a depth image's pixels by the height of their points above the ground plane found by
/// label_ground among them.
ImageLabels labels_from_depth(const cv::Mat& depth, double depth_scale_m, const CameraModel& camera,
                              const GroundLabelConfig& ground_cfg = {},
                              const ProjectionConfig& cfg = {});

/// Labelled pixels of a mask: {traversable, obstacle}.
std::pair<long, long> label_counts(const Mask& mask);

}  // namespace monoscan::selfsup
