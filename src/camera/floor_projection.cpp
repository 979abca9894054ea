#include "camera/floor_projection.hpp"

namespace monoscan::camera {

std::optional<Eigen::Vector2d> pixel_to_floor(const CameraModel& camera,
                                              const Eigen::Vector2d& pixel) {
    const Eigen::Isometry3d T_robot_camera = camera.T_robot_camera();
    const Eigen::Vector3d direction = T_robot_camera.linear() * camera.ray(pixel);
    const Eigen::Vector3d origin = T_robot_camera.translation();
    // Rays that rise or run (nearly) parallel to the floor never reach it.
    if (direction.z() >= -1e-9) return std::nullopt;
    const double s = -origin.z() / direction.z();
    const Eigen::Vector3d hit = origin + s * direction;
    return Eigen::Vector2d(hit.x(), hit.y());
}

std::optional<Eigen::Vector2d> floor_to_pixel(const CameraModel& camera,
                                              const Eigen::Vector2d& floor_point) {
    const Eigen::Vector3d p_robot(floor_point.x(), floor_point.y(), 0.0);
    return camera.project(camera.T_robot_camera().inverse() * p_robot);
}

}  // namespace monoscan::camera
