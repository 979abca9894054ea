#pragma once
// Undistortion and roll correction with cached maps (Visual SLAM with cheap cameras 3): the
// maps are computed once per camera, so each frame costs one cv::remap. With roll correction
// the output is also turned about the optical axis so that the floor's horizon is level; the
// rectified camera model (no distortion, roll 0) describes the output image exactly, so IPM on
// the output agrees with IPM on the input.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/camera_model.hpp"

namespace monoscan::camera {

class Undistorter {
  public:
    /// `correct_roll`: also remove the mounting's roll (estimate it with mount first).
    explicit Undistorter(const CameraModel& camera, bool correct_roll = false);

    /// The rectified image of a raw frame (same size as the camera model).
    void apply(const cv::Mat& raw, cv::Mat& rectified) const;
    /// The camera that the rectified images come from: same size and focal lengths and
    /// principal point, no distortion, roll 0 when corrected.
    const CameraModel& rectified_camera() const { return rectified_; }
    /// Raw pixel -> rectified pixel (the inverse of what the maps do).
    Eigen::Vector2d rectify_point(const Eigen::Vector2d& raw_pixel) const;

  private:
    CameraModel raw_, rectified_;
    Eigen::Matrix3d R_rect_raw_;  // camera-frame rotation from raw to rectified optical axes
    cv::Mat map1_, map2_;
};

}  // namespace monoscan::camera
