#include "camera/undistort.hpp"

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "camera/calibration.hpp"

namespace monoscan::camera {

Undistorter::Undistorter(const CameraModel& camera, bool correct_roll)
    : raw_(camera), rectified_(camera) {
    camera.validate();
    rectified_.distortion = {};
    // A roll about the robot's x axis equals a roll about the optical axis after R_level
    // (core/camera_model.hpp), so turning the optical frame by Rz(roll) removes it:
    // R_robot_rect = R_robot_raw * Rz(roll)^T has roll 0.
    R_rect_raw_.setIdentity();
    if (correct_roll) {
        R_rect_raw_ = Eigen::AngleAxisd(camera.mounting.roll_rad, Eigen::Vector3d::UnitZ());
        rectified_.mounting.roll_rad = 0.0;
    }
    cv::Mat R;
    cv::eigen2cv(R_rect_raw_, R);
    cv::initUndistortRectifyMap(camera_matrix(raw_), distortion_vector(raw_), R,
                                camera_matrix(rectified_), {camera.width, camera.height}, CV_16SC2,
                                map1_, map2_);
}

void Undistorter::apply(const cv::Mat& raw, cv::Mat& rectified) const {
    cv::remap(raw, rectified, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar::all(0));
}

Eigen::Vector2d Undistorter::rectify_point(const Eigen::Vector2d& raw_pixel) const {
    const Eigen::Vector3d ray = R_rect_raw_ * raw_.ray(raw_pixel);
    return {rectified_.fx * ray.x() / ray.z() + rectified_.cx,
            rectified_.fy * ray.y() / ray.z() + rectified_.cy};
}

}  // namespace monoscan::camera
