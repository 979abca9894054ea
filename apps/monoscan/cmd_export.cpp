// `monoscan export rosbag`: a dataset's frames as a ROS 1 bag (Image + CameraInfo + Odometry),
// to play into monoscan_node with `rosbag play` (built with MONOSCAN_WITH_ROS; docs/ros.md).

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "io/dataset.hpp"
#include "ros1/bag_io.hpp"

namespace monoscan::cli {
namespace {
struct ExportRosbagOptions {
    std::filesystem::path dataset, out;
    std::string image_topic = "/camera/image_raw";
    std::string camera_info_topic = "/camera/camera_info";
    std::string odom_topic = "/odom";
    std::string camera_frame = "camera_optical";
};
}  // namespace

void register_export(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("export", "write a dataset in another program's format");
    cmd->require_subcommand(1);
    auto o = std::make_shared<ExportRosbagOptions>();
    auto* r = cmd->add_subcommand(
        "rosbag", "a dataset's frames as Image + CameraInfo (+ Odometry) messages in a ROS 1 bag");
    r->add_option("--dataset", o->dataset, "dataset folder")->required();
    r->add_option("--out", o->out, "bag file to write")->required()->check(non_empty_path());
    r->add_option("--image-topic", o->image_topic, "sensor_msgs/Image topic")
        ->capture_default_str();
    r->add_option("--camera-info-topic", o->camera_info_topic, "sensor_msgs/CameraInfo topic")
        ->capture_default_str();
    r->add_option("--odom-topic", o->odom_topic,
                  "nav_msgs/Odometry topic for the frames' odometry (\"\": none)")
        ->capture_default_str();
    r->add_option("--camera-frame", o->camera_frame, "frame_id of the images and camera_info")
        ->capture_default_str();
    r->callback([o] {
        if (o->image_topic.empty()) throw UsageError("--image-topic must not be empty");
        const io::Dataset d = io::read_dataset(o->dataset);
        ros1::write_dataset_bag(
            d, o->out, {o->image_topic, o->camera_info_topic, o->odom_topic, ""}, o->camera_frame);
        std::cout << "exported " << d.frames.size() << " frames -> " << o->out.string() << "\n";
    });
}

}  // namespace monoscan::cli
