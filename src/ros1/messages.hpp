#pragma once
// Conversions between monoscan's types and ROS 1 messages (sensor_msgs, nav_msgs), with the
// checks a node needs on what arrives. No ROS communication here: plain functions, tested alone.
//
// LaserScan (REP 117): ranges are copied as they are, +inf = no obstacle within range_max, NaN =
// invalid beam; angle_max = angle_min + (n - 1) * angle_increment, so angle_increment =
// (angle_max - angle_min) / (n - 1); time_increment and scan_time are 0 (a camera sees every beam
// at once). The per-beam range sigma (metres, NaN for +inf and invalid beams) goes into
// `intensities`, one per beam: LaserScan has no field for it, and intensities is the per-beam
// float array every tool already carries along (docs/ros.md).

#include <optional>
#include <string>

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/camera_model.hpp"
#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "io/scan_service.hpp"

namespace monoscan::ros1 {

/// RangeScan -> LaserScan as described above. Throws std::invalid_argument for an inconsistent
/// scan (RangeScan::validate) or an empty one.
sensor_msgs::LaserScan to_laser_scan(const RangeScan& scan, const ::ros::Time& stamp,
                                     const std::string& frame_id);
/// LaserScan -> RangeScan (stamp from the header; sigmas empty: a laser's intensities are not
/// sigmas). Throws std::invalid_argument when the message is inconsistent (no beams, non-finite
/// angles or limits, intensities of another count are ignored).
RangeScan from_laser_scan(const sensor_msgs::LaserScan& message);

/// An image message as 8-bit BGR of the expected size, or why not.
struct ImageConversion {
    cv::Mat bgr;        ///< CV_8UC3, its own copy of the pixels; empty on error
    std::string error;  ///< "" when ok, else one line (encoding, size, truncated data)
};
/// Encodings taken: bgr8, rgb8, bgra8, rgba8, mono8 (grey is spread to three channels).
ImageConversion image_to_bgr(const sensor_msgs::Image& message, int width, int height);
/// The same without a size check (any size; for reading bags).
ImageConversion image_to_bgr(const sensor_msgs::Image& message);
/// CV_8UC3 BGR -> bgr8 image message. Throws std::invalid_argument for another type.
sensor_msgs::Image to_image_message(const cv::Mat& bgr, const ::ros::Time& stamp,
                                    const std::string& frame_id);

/// The camera's intrinsics as CameraInfo (plumb_bob, 5 distortion terms, R = identity,
/// P = [K | 0]).
sensor_msgs::CameraInfo to_camera_info(const CameraModel& camera, const ::ros::Time& stamp,
                                       const std::string& frame_id);
/// "" when the CameraInfo describes `camera` (same size; fx, fy, cx, cy within 0.5 px; the
/// distortion terms it gives within 1e-3 of the camera's), else one line naming what differs.
std::string camera_info_mismatch(const sensor_msgs::CameraInfo& info, const CameraModel& camera);
/// A camera with the CameraInfo's size and intrinsics (plumb_bob or rational_polynomial whose
/// terms past the fifth are 0; zero skew) and the given mounting. Throws monoscan::Error naming
/// `source` when the intrinsics are impossible or the distortion model is another.
CameraModel camera_from_info(const sensor_msgs::CameraInfo& info, const CameraMounting& mounting,
                             const std::string& source);

/// The mounting that CameraModel::T_robot_camera() turns back into T_base_optical: the camera
/// centre's x, y and height in the base frame, and yaw, pitch, roll of its optical frame (base
/// frame on the floor, x forward, z up; the optical frame as OpenCV's).
CameraMounting mounting_from_transform(const Eigen::Isometry3d& T_base_optical);

/// A local grid (io::local_grid) as OccupancyGrid: the same cells, origin at its lower-left
/// corner, rows from the bottom (as both).
nav_msgs::OccupancyGrid to_occupancy_grid(const io::LocalGrid& grid, const ::ros::Time& stamp,
                                          const std::string& frame_id);

/// The planar pose of an odometry message (x, y, yaw of its orientation).
Pose2 pose_from_odometry(const nav_msgs::Odometry& message);
nav_msgs::Odometry to_odometry(const Pose2& pose, const ::ros::Time& stamp,
                               const std::string& frame_id, const std::string& child_frame_id);

/// Seconds <-> ros::Time. Throws std::invalid_argument for a negative or non-finite time, or one
/// past ROS 1's 32-bit seconds.
::ros::Time to_ros_time(double seconds);

}  // namespace monoscan::ros1
