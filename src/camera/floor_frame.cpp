#include "camera/floor_frame.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace monoscan::camera {

std::optional<Eigen::Isometry3d> pose_at(const std::vector<StampedPose3>& poses, double stamp,
                                         double max_gap_s) {
    const auto after =
        std::lower_bound(poses.begin(), poses.end(), stamp,
                         [](const StampedPose3& p, double t) { return p.stamp < t; });
    if (after == poses.end()) return std::nullopt;
    if (after->stamp == stamp) return after->T_world_camera;
    if (after == poses.begin()) return std::nullopt;
    const StampedPose3& a = *(after - 1);
    const StampedPose3& b = *after;
    if (b.stamp - a.stamp > max_gap_s) return std::nullopt;
    const double f = (stamp - a.stamp) / (b.stamp - a.stamp);
    const Eigen::Quaterniond qa(a.T_world_camera.linear()), qb(b.T_world_camera.linear());
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = qa.slerp(f, qb).toRotationMatrix();
    T.translation() = (1 - f) * a.T_world_camera.translation() + f * b.T_world_camera.translation();
    return T;
}

Eigen::Vector3d world_up(const std::vector<Eigen::Isometry3d>& T_world_camera,
                         const std::vector<Eigen::Vector3d>& floor_normal_camera) {
    if (T_world_camera.empty() || T_world_camera.size() != floor_normal_camera.size())
        throw std::invalid_argument("world_up: one floor normal per camera pose, at least one");
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < T_world_camera.size(); ++i)
        sum += T_world_camera[i].linear() * floor_normal_camera[i].normalized();
    if (sum.norm() < 1e-9) throw std::invalid_argument("world_up: the floor normals cancel out");
    return sum.normalized();
}

FloorFrame::FloorFrame(const Eigen::Vector3d& up_direction) : up(up_direction.normalized()) {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    if (std::abs(axis.dot(up)) > 0.9) axis = Eigen::Vector3d::UnitY();
    e1 = (axis - axis.dot(up) * up).normalized();
    e2 = up.cross(e1);
}

Pose2 FloorFrame::robot_pose(const Eigen::Isometry3d& T_world_camera) const {
    const Eigen::Vector3d c = T_world_camera.translation();
    const Eigen::Vector3d forward = T_world_camera.linear() * Eigen::Vector3d::UnitZ();
    return Pose2(c.dot(e1), c.dot(e2), std::atan2(forward.dot(e2), forward.dot(e1)));
}

}  // namespace monoscan::camera
