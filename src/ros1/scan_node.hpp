#pragma once
// monoscan_node: images in, LaserScans out (docs/ros.md). Subscribes `image` (+ `camera_info`),
// publishes `scan` (sensor_msgs/LaserScan, ros1/messages.hpp) and, when asked, `local_map`
// (nav_msgs/OccupancyGrid of the one scan). The scanner is `monoscan scan`'s
// (io::FileScanner), with the parameters that mirror its options.
//
// Promises:
//  - lazy: `image` and `camera_info` are subscribed only while someone subscribes to `scan` or
//    `local_map`; without subscribers the node does no work at all;
//  - a slow frame is dropped, never queued: the image subscription keeps one message, so frames
//    that arrive while one is scanned replace each other and only the newest waits;
//  - bad input (wrong encoding or size, camera_info missing or not matching the model, tf that
//    never arrives) is logged, throttled, with what is wrong, and the node keeps running.
//
// Mounting: at the first frame, tf base_frame -> the image's frame (the optical frame) is
// waited for up to tf_timeout_s; if it arrives its mounting (ros1::mounting_from_transform)
// replaces the camera file's, else the camera file's stays (logged once).
// Scan frame: with frame_id empty (default), the scan is in "<image frame>_floor", the camera's
// projection on the floor (origin below the camera centre, x along the camera's heading), which
// the node broadcasts as a static transform from base_frame; with frame_id set, the scan is in
// that frame taken as the mounting's robot frame (ranges from its origin, as `monoscan scan`).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include "io/scan_service.hpp"

namespace tf2_ros {
class Buffer;
class TransformListener;
class StaticTransformBroadcaster;
}  // namespace tf2_ros

namespace monoscan::ros1 {

/// The node's private parameters (~name), with their defaults.
struct NodeSettings {
    std::string model;    ///< ~model: model file from `monoscan train` (required)
    std::string camera;   ///< ~camera: camera YAML with intrinsics and mount keys, or
    std::string dataset;  ///< ~dataset: a dataset folder whose camera and range limits are used
    int columns = 32;     ///< ~columns: beams per scan, 0 = one per image column (scan --columns)
    double range_min_m = -1;               ///< ~range_min: metres; < 0 = the dataset's, else 0
    double range_max_m = -1;               ///< ~range_max: metres; < 0 = the dataset's, else 5
    std::string frame_id;                  ///< ~frame_id: "" = "<image frame>_floor" (see above)
    std::string base_frame = "base_link";  ///< ~base_frame: the robot frame, on the floor
    bool use_tf = true;                    ///< ~use_tf: look the mounting up in tf
    double tf_timeout_s = 1.0;             ///< ~tf_timeout: seconds to wait at the first frame
    bool publish_local_map = false;        ///< ~publish_local_map
    double local_map_resolution_m = 0.05;  ///< ~local_map_resolution
    bool check_camera_info = true;         ///< ~check_camera_info: compare with the model's camera
    /// Reads the parameters from the private node handle. Throws monoscan::Error naming the
    /// parameter when one is missing or impossible.
    static NodeSettings from_parameters(const ::ros::NodeHandle& private_nh);
};

/// What the node did, for its log line at exit and for tests.
struct NodeCounters {
    std::size_t received = 0;   ///< images taken from the queue
    std::size_t published = 0;  ///< scans published
    std::size_t rejected = 0;   ///< images refused (encoding, size, camera_info mismatch)
    /// Per published scan, ms from the image's receipt by the node to its scan's publication.
    std::vector<double> latency_ms;
    /// Per published scan, the CPU time (ms) its callback took: the cost of a frame on one core.
    std::vector<double> cpu_ms;
};

class ScanNode {
  public:
    /// Loads the model and the camera; advertises `scan` (and `local_map`). Throws
    /// monoscan::Error for a bad parameter, model or camera file.
    ScanNode(::ros::NodeHandle nh, ::ros::NodeHandle private_nh);
    ~ScanNode();
    ScanNode(const ScanNode&) = delete;
    ScanNode& operator=(const ScanNode&) = delete;

    const NodeCounters& counters() const { return counters_; }
    /// "scanned N frames (...), latency median X ms ...": one line for the log.
    std::string summary() const;

  private:
    void update_subscriptions();
    void on_camera_info(const sensor_msgs::CameraInfo::ConstPtr& info);
    void on_image(const ::ros::MessageEvent<sensor_msgs::Image const>& event);
    void process(const ::ros::MessageEvent<sensor_msgs::Image const>& event);
    void report(bool error, const std::string& text);
    void resolve_mounting(const std::string& optical_frame);
    std::string scan_frame(const std::string& optical_frame) const;

    ::ros::NodeHandle nh_, pnh_;
    NodeSettings settings_;
    std::unique_ptr<io::FileScanner> scanner_;
    CameraMounting file_mounting_;  ///< the camera file's
    std::string camera_source_;
    ::ros::Publisher scan_pub_, map_pub_;
    ::ros::Subscriber image_sub_, info_sub_;
    bool subscribed_ = false;
    sensor_msgs::CameraInfo::ConstPtr last_info_;
    std::optional<std::string> mounting_frame_;  ///< the optical frame the mounting is for
    CameraMounting mounting_;                    ///< the mounting in use
    std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
    std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
    std::unique_ptr<tf2_ros::StaticTransformBroadcaster> tf_broadcaster_;
    NodeCounters counters_;
    std::map<std::string, ::ros::WallTime> last_reported_;  ///< report(): when each was logged
};

}  // namespace monoscan::ros1
