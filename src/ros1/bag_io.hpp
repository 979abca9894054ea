#pragma once
// rosbag files (ROS 1 bag format 2.0) in and out, behind a header without ROS types (the CLI,
// which is C++20, includes it; the ROS code behind it is C++17, cmake/ros.cmake).
//  - reading: the messages of an image topic (sensor_msgs/Image: bgr8, rgb8, bgra8, rgba8,
//    mono8), the first CameraInfo of a camera_info topic, the poses of a nav_msgs/Odometry
//    topic and the scans of a sensor_msgs/LaserScan topic, all with their header stamps;
//  - writing: a dataset's frames as Image + CameraInfo (+ Odometry) messages, or scans as
//    LaserScan messages (ros1/messages.hpp: +inf/NaN per REP 117, sigmas in intensities).
// A bag's record time cannot be 0 (rosbag refuses times below ros::TIME_MIN), so a message
// stamped 0 is recorded at TIME_MIN; its header keeps 0, and the readers use the header.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/camera_model.hpp"
#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "io/dataset.hpp"

namespace monoscan::ros1 {

/// Topic names; "" = not read / not written.
struct BagTopics {
    std::string image;
    std::string camera_info;
    std::string odom;
    std::string scan;
};

struct BagMetadata {
    std::size_t images = 0;  ///< messages on the image topic
    std::optional<CameraModel>
        camera_info;                  ///< the first CameraInfo's intrinsics (mounting default)
    std::vector<double> odom_stamps;  ///< seconds, in bag order
    std::vector<Pose2> odom_poses;
    std::vector<RangeScan> scans;     ///< stamps from the headers, sigmas empty
    std::vector<std::string> topics;  ///< every topic of the bag, "name (type)", for messages
};

/// Everything but the images. Throws monoscan::Error naming the bag when it cannot be read, a
/// topic given in `topics` has no messages in it (the message lists the bag's topics), or a
/// topic holds messages of another type.
BagMetadata read_bag_metadata(const std::filesystem::path& bag, const BagTopics& topics);

/// Calls on_image(index, header stamp in seconds, BGR image) for each message of the image
/// topic, in bag order. Throws monoscan::Error naming the bag, the topic and the message's index
/// on an encoding that is not taken or truncated data.
void for_each_bag_image(const std::filesystem::path& bag, const std::string& topic,
                        const std::function<void(std::size_t, double, const cv::Mat&)>& on_image);

/// A dataset's frames as a bag: per frame an Image (bgr8) on topics.image and a CameraInfo on
/// topics.camera_info, both in frame `camera_frame`, and where the frame has odometry an
/// Odometry (odom -> base_link) on topics.odom; all stamped with the frame's stamp. Written to a
/// temporary file and renamed. Throws monoscan::Error naming a file that cannot be read or
/// written.
void write_dataset_bag(const io::Dataset& dataset, const std::filesystem::path& bag,
                       const BagTopics& topics, const std::string& camera_frame);

/// Scans as LaserScan messages on `topic` in `frame_id`, stamped with their stamps; atomically.
void write_scans_bag(const std::vector<RangeScan>& scans, const std::filesystem::path& bag,
                     const std::string& topic, const std::string& frame_id);

}  // namespace monoscan::ros1
