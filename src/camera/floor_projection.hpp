#pragma once
// Inverse perspective mapping for a camera above a flat floor (the floor is the robot frame's
// z = 0 plane): pixel <-> floor point, using the intrinsics, distortion and mounting of a
// CameraModel. This is what turns a floor-boundary row into a range (PixelLaser 2.5,
// Visual SLAM with cheap cameras 3).

#include <optional>

#include <Eigen/Core>

#include "core/camera_model.hpp"

namespace monoscan::camera {

/// The floor point (robot frame x, y in metres) seen at `pixel`; nullopt when the pixel's ray
/// does not hit the floor in front of the camera (at or above the horizon).
std::optional<Eigen::Vector2d> pixel_to_floor(const CameraModel& camera,
                                              const Eigen::Vector2d& pixel);

/// The pixel that sees the floor point (robot frame x, y); nullopt when it is behind the camera.
/// The pixel may lie outside the image.
std::optional<Eigen::Vector2d> floor_to_pixel(const CameraModel& camera,
                                              const Eigen::Vector2d& floor_point);

}  // namespace monoscan::camera
