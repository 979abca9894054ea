#pragma once
// A pinhole camera with OpenCV's 5-term distortion (k1, k2, p1, p2, k3) and its mounting on the
// robot. Frames:
//  - camera (optical) frame: OpenCV's, x right, y down, z forward along the optical axis;
//  - robot frame: x forward, y left, z up, origin on the floor below the robot's centre.
// Pixel coordinates are OpenCV's: (u, v) = (column, row), pixel centres at integers.
//
// The mounting places the camera centre at (x_m, y_m, height_m) in the robot frame with
// R_robot_camera = Rz(yaw) * Ry(pitch) * Rx(roll) * R_level, where R_level turns optical axes
// into robot axes (z->x, x->-y, y->-z). So pitch > 0 tilts the camera down toward the floor,
// yaw > 0 turns it left, and roll turns it about its own optical axis (right-handed).

#include <array>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace monoscan {

struct CameraMounting {
    double height_m = 0.30;  ///< camera centre above the floor
    double pitch_rad = 0.0;  ///< > 0 looks down
    double roll_rad = 0.0;   ///< about the optical axis
    double yaw_rad = 0.0;    ///< > 0 looks left
    double x_m = 0.0;        ///< forward offset from the robot centre
    double y_m = 0.0;        ///< left offset from the robot centre
};

struct CameraModel {
    int width = 640;                     ///< pixels
    int height = 480;                    ///< pixels
    double fx = 525.0, fy = 525.0;       ///< focal lengths, pixels
    double cx = 319.5, cy = 239.5;       ///< principal point, pixels
    std::array<double, 5> distortion{};  ///< k1, k2, p1, p2, k3 (OpenCV order)
    CameraMounting mounting;

    /// Rigid transform taking camera-frame points into the robot frame.
    Eigen::Isometry3d T_robot_camera() const;

    /// Camera-frame point -> pixel (with distortion). nullopt when the point is not in front of
    /// the camera (z <= 1 mm). The pixel may lie outside the image.
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_camera) const;
    /// Pixel -> ray direction in the camera frame, normalised to z = 1 (distortion removed).
    Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const;

    /// Normalised image coordinates (x/z, y/z) -> distorted normalised coordinates.
    Eigen::Vector2d distort(const Eigen::Vector2d& normalized) const;
    /// Inverse of distort() by fixed-point iteration (as cv::undistortPoints).
    Eigen::Vector2d undistort(const Eigen::Vector2d& distorted) const;

    bool has_distortion() const;
    bool contains(const Eigen::Vector2d& pixel) const;  ///< inside [0, width) x [0, height)
    /// Throws std::invalid_argument naming the field when a value is impossible.
    void validate() const;
};

}  // namespace monoscan
