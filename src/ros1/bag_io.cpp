#include "ros1/bag_io.hpp"

#include <unistd.h>

#include <exception>
#include <set>
#include <string>
#include <system_error>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>

#include "core/error.hpp"
#include "io/frame_data.hpp"
#include "ros1/messages.hpp"

namespace monoscan::ros1 {
namespace fs = std::filesystem;
namespace {

::ros::Time record_time(double stamp) {
    const ::ros::Time t = to_ros_time(stamp);
    return t < ::ros::TIME_MIN ? ::ros::TIME_MIN : t;
}

void open_for_reading(rosbag::Bag& b, const fs::path& bag) {
    if (!fs::is_regular_file(bag)) throw Error(bag.string(), 0, "no such file");
    try {
        b.open(bag.string(), rosbag::bagmode::Read);
    } catch (const std::exception& e) {
        throw Error(bag.string(), 0, std::string("not a readable bag: ") + e.what());
    }
}

/// Checks that `topic` has messages of `type` in the bag; their count.
std::size_t check_topic(const rosbag::Bag& b, const fs::path& bag, const std::string& topic,
                        const std::string& type, const std::vector<std::string>& all) {
    rosbag::View view(b, rosbag::TopicQuery(topic));
    std::size_t n = 0;
    for (const rosbag::ConnectionInfo* c : view.getConnections())
        if (c->datatype != type)
            throw Error(bag.string(), 0,
                        "topic " + topic + " holds " + c->datatype + " messages, not " + type);
    n = view.size();
    if (n == 0) {
        std::string list;
        for (const auto& t : all) list += (list.empty() ? "" : ", ") + t;
        throw Error(bag.string(), 0,
                    "no " + type + " messages on topic " + topic +
                        " (the bag has: " + (list.empty() ? std::string("no topics") : list) + ")");
    }
    return n;
}

/// Writes through `write(tmp)` into a temporary bag beside `bag`, renamed on success.
template <typename Write>
void write_bag_atomic(const fs::path& bag, Write write) {
    if (!bag.parent_path().empty()) fs::create_directories(bag.parent_path());
    const fs::path tmp = bag.string() + ".tmp-" + std::to_string(::getpid());
    try {
        rosbag::Bag b;
        try {
            b.open(tmp.string(), rosbag::bagmode::Write);
        } catch (const std::exception& e) {
            throw Error(bag.string(), 0, std::string("cannot write: ") + e.what());
        }
        write(b);
        b.close();
        fs::rename(tmp, bag);
    } catch (...) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw;
    }
}

}  // namespace

BagMetadata read_bag_metadata(const fs::path& bag, const BagTopics& topics) {
    rosbag::Bag b;
    open_for_reading(b, bag);
    BagMetadata m;
    {
        rosbag::View all(b);
        std::set<std::string> seen;
        for (const rosbag::ConnectionInfo* c : all.getConnections())
            if (seen.insert(c->topic).second)
                m.topics.push_back(c->topic + " (" + c->datatype + ")");
    }
    if (!topics.image.empty())
        m.images = check_topic(b, bag, topics.image, "sensor_msgs/Image", m.topics);
    if (!topics.camera_info.empty()) {
        check_topic(b, bag, topics.camera_info, "sensor_msgs/CameraInfo", m.topics);
        rosbag::View view(b, rosbag::TopicQuery(topics.camera_info));
        const auto info = view.begin()->instantiate<sensor_msgs::CameraInfo>();
        m.camera_info = camera_from_info(*info, CameraMounting{},
                                         bag.string() + " (" + topics.camera_info + ")");
    }
    if (!topics.odom.empty()) {
        check_topic(b, bag, topics.odom, "nav_msgs/Odometry", m.topics);
        for (const rosbag::MessageInstance& mi : rosbag::View(b, rosbag::TopicQuery(topics.odom))) {
            const auto odom = mi.instantiate<nav_msgs::Odometry>();
            m.odom_stamps.push_back(odom->header.stamp.toSec());
            m.odom_poses.push_back(pose_from_odometry(*odom));
        }
    }
    if (!topics.scan.empty()) {
        check_topic(b, bag, topics.scan, "sensor_msgs/LaserScan", m.topics);
        std::size_t k = 0;
        for (const rosbag::MessageInstance& mi : rosbag::View(b, rosbag::TopicQuery(topics.scan))) {
            try {
                m.scans.push_back(from_laser_scan(*mi.instantiate<sensor_msgs::LaserScan>()));
            } catch (const std::invalid_argument& e) {
                throw Error(bag.string(), 0,
                            topics.scan + " message " + std::to_string(k) + ": " + e.what());
            }
            ++k;
        }
    }
    return m;
}

void for_each_bag_image(const fs::path& bag, const std::string& topic,
                        const std::function<void(std::size_t, double, const cv::Mat&)>& on_image) {
    rosbag::Bag b;
    open_for_reading(b, bag);
    std::size_t k = 0;
    for (const rosbag::MessageInstance& mi : rosbag::View(b, rosbag::TopicQuery(topic))) {
        const auto image = mi.instantiate<sensor_msgs::Image>();
        if (!image)
            throw Error(bag.string(), 0,
                        topic + " message " + std::to_string(k) + " is a " + mi.getDataType() +
                            ", not a sensor_msgs/Image");
        const ImageConversion c = image_to_bgr(*image);
        if (!c.error.empty())
            throw Error(bag.string(), 0, topic + " message " + std::to_string(k) + ": " + c.error);
        on_image(k, image->header.stamp.toSec(), c.bgr);
        ++k;
    }
}

void write_dataset_bag(const io::Dataset& dataset, const fs::path& bag, const BagTopics& topics,
                       const std::string& camera_frame) {
    write_bag_atomic(bag, [&](rosbag::Bag& b) {
        for (const io::FrameRecord& rec : dataset.frames) {
            const ::ros::Time stamp = to_ros_time(rec.stamp);
            const ::ros::Time when = record_time(rec.stamp);
            if (!topics.image.empty())
                b.write(topics.image, when,
                        to_image_message(io::load_frame_image(dataset, rec), stamp, camera_frame));
            if (!topics.camera_info.empty())
                b.write(topics.camera_info, when,
                        to_camera_info(dataset.info.camera, stamp, camera_frame));
            if (!topics.odom.empty() && rec.odom)
                b.write(topics.odom, when, to_odometry(*rec.odom, stamp, "odom", "base_link"));
        }
    });
}

void write_scans_bag(const std::vector<RangeScan>& scans, const fs::path& bag,
                     const std::string& topic, const std::string& frame_id) {
    write_bag_atomic(bag, [&](rosbag::Bag& b) {
        for (const RangeScan& s : scans)
            b.write(topic, record_time(s.stamp), to_laser_scan(s, to_ros_time(s.stamp), frame_id));
    });
}

}  // namespace monoscan::ros1
