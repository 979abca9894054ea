#pragma once
// Robot poses on the floor from 3-D camera poses (a motion-capture or SLAM trajectory, such as
// a TUM RGB-D groundtruth.txt). The world of such a trajectory has its own axes, with "up" in
// any direction; the floor normals a depth camera sees in each frame (camera/floor_from_depth)
// give it. A 2-D frame on that floor then turns each camera pose into the pose of the robot
// below it: the camera centre projected onto the floor, heading along the optical axis.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "core/pose2.hpp"

namespace monoscan::camera {

/// A camera pose at a time: T_world_camera with the camera's optical axes (x right, y down,
/// z forward).
struct StampedPose3 {
    double stamp = 0.0;  ///< seconds
    Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
};

/// The pose at `stamp`, interpolated between the two poses around it (translation linearly,
/// rotation by slerp). nullopt when `stamp` lies outside the trajectory or the two poses are
/// more than max_gap_s apart (a gap in the tracking). `poses` must be sorted by stamp.
std::optional<Eigen::Isometry3d> pose_at(const std::vector<StampedPose3>& poses, double stamp,
                                         double max_gap_s);

/// The world's up direction: the mean of the frames' floor normals (unit, camera frame,
/// pointing up) turned into the world by their camera poses, normalised. Throws
/// std::invalid_argument when the lists differ in length or are empty.
Eigen::Vector3d world_up(const std::vector<Eigen::Isometry3d>& T_world_camera,
                         const std::vector<Eigen::Vector3d>& floor_normal_camera);

/// Axes on the floor: e1 is the world's x axis laid onto the floor (its y axis where x is
/// nearly vertical), e2 = up x e1, so (e1, e2, up) is right-handed.
struct FloorFrame {
    Eigen::Vector3d up, e1, e2;
    explicit FloorFrame(const Eigen::Vector3d& up_direction);
    /// The robot below the camera: position of the camera centre along e1, e2; heading of the
    /// optical axis laid onto the floor, counter-clockwise from e1 (a camera mounted with yaw
    /// 0, x 0, y 0, as monoscan import writes the mounting).
    Pose2 robot_pose(const Eigen::Isometry3d& T_world_camera) const;
};

}  // namespace monoscan::camera
