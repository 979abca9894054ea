#pragma once
// SE(2) rigid transform. Names carry frames: `T_world_robot` maps robot-frame points into the
// world frame, so T_a_c = T_a_b * T_b_c (Sophus convention).

#include <Eigen/Core>

namespace monoscan {

struct Pose2 {
    double x = 0.0;      ///< metres
    double y = 0.0;      ///< metres
    double theta = 0.0;  ///< radians, counter-clockwise, kept in (-pi, pi]

    Pose2() = default;
    Pose2(double x_m, double y_m, double theta_rad);

    /// Composition: (*this) * other, i.e. apply `other` first, then `*this`.
    Pose2 operator*(const Pose2& other) const;
    Pose2 inverse() const;
    /// The pose of `other` seen from this pose: inverse() * other.
    Pose2 between(const Pose2& other) const;
    /// Maps a point given in this pose's frame into the parent frame.
    Eigen::Vector2d operator*(const Eigen::Vector2d& point) const;

    Eigen::Matrix3d matrix() const;  ///< homogeneous 3x3
};

/// Wraps an angle into (-pi, pi].
double normalize_angle(double angle_rad);

}  // namespace monoscan
