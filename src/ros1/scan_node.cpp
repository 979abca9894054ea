#include "ros1/scan_node.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#include <Eigen/Geometry>

#include "core/error.hpp"
#include "io/dataset.hpp"
#include "ros1/messages.hpp"

namespace monoscan::ros1 {
namespace {

Error parameter_error(const std::string& name, const std::string& why) {
    return Error("parameter ~" + name + ": " + why);
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return std::nan("");
    const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

/// CPU time of the calling thread: what a frame costs on one core, however busy the machine.
double thread_cpu_ms() {
    timespec t{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

Eigen::Isometry3d to_eigen(const geometry_msgs::Transform& t) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                     .normalized()
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
    return T;
}

}  // namespace

NodeSettings NodeSettings::from_parameters(const ::ros::NodeHandle& pnh) {
    NodeSettings s;
    pnh.param<std::string>("model", s.model, s.model);
    pnh.param<std::string>("camera", s.camera, s.camera);
    pnh.param<std::string>("dataset", s.dataset, s.dataset);
    pnh.param("columns", s.columns, s.columns);
    pnh.param("range_min", s.range_min_m, s.range_min_m);
    pnh.param("range_max", s.range_max_m, s.range_max_m);
    pnh.param<std::string>("frame_id", s.frame_id, s.frame_id);
    pnh.param<std::string>("base_frame", s.base_frame, s.base_frame);
    pnh.param("use_tf", s.use_tf, s.use_tf);
    pnh.param("tf_timeout", s.tf_timeout_s, s.tf_timeout_s);
    pnh.param("publish_local_map", s.publish_local_map, s.publish_local_map);
    pnh.param("local_map_resolution", s.local_map_resolution_m, s.local_map_resolution_m);
    pnh.param("check_camera_info", s.check_camera_info, s.check_camera_info);
    if (s.model.empty()) throw parameter_error("model", "is required (a model file)");
    if (s.camera.empty() == s.dataset.empty())
        throw parameter_error("camera", "give exactly one of ~camera (camera YAML) and ~dataset");
    if (s.columns < 0) throw parameter_error("columns", "must be >= 0 (0 = every column)");
    if (!std::isfinite(s.range_min_m) || !std::isfinite(s.range_max_m))
        throw parameter_error("range_max", "range limits must be finite");
    if (!(s.tf_timeout_s >= 0 && s.tf_timeout_s <= 60))
        throw parameter_error("tf_timeout", "must be 0 to 60 seconds");
    if (!(s.local_map_resolution_m > 0.001 && s.local_map_resolution_m <= 10))
        throw parameter_error("local_map_resolution", "must be in (0.001, 10] metres");
    if (s.base_frame.empty()) throw parameter_error("base_frame", "must not be empty");
    return s;
}

ScanNode::ScanNode(::ros::NodeHandle nh, ::ros::NodeHandle private_nh)
    : nh_(std::move(nh)), pnh_(std::move(private_nh)) {
    settings_ = NodeSettings::from_parameters(pnh_);
    io::FileScanner::Settings s;
    s.model = settings_.model;
    s.columns = settings_.columns;
    s.range_min_m = 0.0;
    s.range_max_m = 5.0;
    if (!settings_.dataset.empty()) {
        const io::Dataset d = io::read_dataset(settings_.dataset);
        s.camera = d.info.camera;
        s.camera_source = (d.root / "dataset.yaml").string();
        s.range_min_m = d.info.range_min_m;
        s.range_max_m = d.info.range_max_m;
    } else {
        s.camera = io::read_camera_file(settings_.camera);
        s.camera_source = settings_.camera;
    }
    if (settings_.range_min_m >= 0) s.range_min_m = settings_.range_min_m;
    if (settings_.range_max_m >= 0) s.range_max_m = settings_.range_max_m;
    camera_source_ = s.camera_source;
    file_mounting_ = s.camera.mounting;
    mounting_ = file_mounting_;
    scanner_ = std::make_unique<io::FileScanner>(std::move(s));

    if (settings_.use_tf) {
        tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
        tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
    }
    tf_broadcaster_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
    const auto changed = [this](const ::ros::SingleSubscriberPublisher&) {
        update_subscriptions();
    };
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 1, changed, changed);
    if (settings_.publish_local_map)
        map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("local_map", 1, changed, changed);
    ROS_INFO_STREAM("monoscan_node: model " << settings_.model << ", camera " << camera_source_
                                            << ", " << settings_.columns << " beams; waiting for "
                                            << "subscribers of " << scan_pub_.getTopic());
}

ScanNode::~ScanNode() = default;

void ScanNode::update_subscriptions() {
    const bool wanted =
        scan_pub_.getNumSubscribers() > 0 || (map_pub_ && map_pub_.getNumSubscribers() > 0);
    if (wanted == subscribed_) return;
    subscribed_ = wanted;
    if (wanted) {
        // Queue 1: a frame that arrives while another is scanned replaces the one waiting, so
        // a slow frame makes the node drop frames, never fall behind.
        image_sub_ = nh_.subscribe("image", 1, &ScanNode::on_image, this,
                                   ::ros::TransportHints().tcpNoDelay());
        info_sub_ = nh_.subscribe("camera_info", 1, &ScanNode::on_camera_info, this);
        ROS_INFO_STREAM("monoscan_node: subscribed to " << image_sub_.getTopic());
    } else {
        image_sub_.shutdown();
        info_sub_.shutdown();
        ROS_INFO("monoscan_node: no subscribers left, image unsubscribed");
    }
}

void ScanNode::on_camera_info(const sensor_msgs::CameraInfo::ConstPtr& info) { last_info_ = info; }

std::string ScanNode::scan_frame(const std::string& optical_frame) const {
    if (!settings_.frame_id.empty()) return settings_.frame_id;
    return (optical_frame.empty() ? std::string("camera") : optical_frame) + "_floor";
}

void ScanNode::resolve_mounting(const std::string& optical_frame) {
    mounting_frame_ = optical_frame;
    mounting_ = file_mounting_;
    std::string source = camera_source_;
    if (settings_.use_tf && optical_frame.empty()) {
        ROS_WARN_STREAM(
            "monoscan_node: images have no frame_id, so no tf can give the "
            "mounting; using the mounting of "
            << camera_source_);
    } else if (settings_.use_tf) {
        std::string why;
        if (tf_buffer_->canTransform(settings_.base_frame, optical_frame, ::ros::Time(0),
                                     ::ros::Duration(settings_.tf_timeout_s), &why)) {
            const auto t =
                tf_buffer_->lookupTransform(settings_.base_frame, optical_frame, ::ros::Time(0));
            mounting_ = mounting_from_transform(to_eigen(t.transform));
            source = "tf " + settings_.base_frame + " -> " + optical_frame;
        } else {
            ROS_WARN_STREAM("monoscan_node: no tf "
                            << settings_.base_frame << " -> " << optical_frame << " within "
                            << settings_.tf_timeout_s << " s (" << why
                            << "); using the mounting of " << camera_source_);
        }
    }
    CameraMounting scanner_mounting = mounting_;
    if (settings_.frame_id.empty()) {
        // The camera's floor projection: ranges from the point below the camera, bearings from
        // its heading; base_frame -> that frame is broadcast so the scan can be placed.
        scanner_mounting.x_m = scanner_mounting.y_m = scanner_mounting.yaw_rad = 0.0;
        geometry_msgs::TransformStamped t;
        t.header.stamp = ::ros::Time::now();
        t.header.frame_id = settings_.base_frame;
        t.child_frame_id = scan_frame(optical_frame);
        t.transform.translation.x = mounting_.x_m;
        t.transform.translation.y = mounting_.y_m;
        t.transform.rotation.z = std::sin(mounting_.yaw_rad / 2);
        t.transform.rotation.w = std::cos(mounting_.yaw_rad / 2);
        tf_broadcaster_->sendTransform(t);
    }
    try {
        scanner_->set_mounting(scanner_mounting);
    } catch (const std::exception& e) {
        ROS_ERROR_STREAM("monoscan_node: the mounting of " << source << " leaves no floor to scan ("
                                                           << e.what() << "); keeping "
                                                           << camera_source_ << "'s");
        scanner_->set_mounting(file_mounting_);
        return;
    }
    char text[160];
    std::snprintf(text, sizeof text, "height %.3f m, pitch %.2f deg, roll %.2f deg",
                  mounting_.height_m, mounting_.pitch_rad * 180 / M_PI,
                  mounting_.roll_rad * 180 / M_PI);
    ROS_INFO_STREAM("monoscan_node: mounting from " << source << ": " << text << "; scans in "
                                                    << scan_frame(optical_frame));
}

void ScanNode::report(bool error, const std::string& text) {
    // Each distinct problem is logged at once, then at most every 5 s: a camera that sends
    // nothing but bad frames does not flood the log, and a second kind of problem is not hidden
    // behind the first.
    const ::ros::WallTime now = ::ros::WallTime::now();
    const auto it = last_reported_.find(text);
    if (it != last_reported_.end() && (now - it->second).toSec() < 5.0) return;
    last_reported_[text] = now;
    if (error)
        ROS_ERROR_STREAM("monoscan_node: " << text);
    else
        ROS_WARN_STREAM("monoscan_node: " << text);
}

void ScanNode::on_image(const ::ros::MessageEvent<sensor_msgs::Image const>& event) {
    try {
        process(event);
    } catch (const std::exception& e) {  // a bug or a resource problem: logged, next frame
        ++counters_.rejected;
        report(true, std::string("frame not scanned: ") + e.what());
    }
}

void ScanNode::process(const ::ros::MessageEvent<sensor_msgs::Image const>& event) {
    const ::ros::Time receipt = event.getReceiptTime();
    const double cpu0 = thread_cpu_ms();
    const sensor_msgs::Image& image = *event.getConstMessage();
    if (scan_pub_.getNumSubscribers() == 0 && !(map_pub_ && map_pub_.getNumSubscribers() > 0)) {
        update_subscriptions();  // the last subscriber left: no work
        return;
    }
    ++counters_.received;
    const CameraModel& camera = scanner_->camera();
    if (settings_.check_camera_info) {
        if (!last_info_) {
            report(false, "no camera_info on " + info_sub_.getTopic() +
                              " yet; scanning with the intrinsics of " + camera_source_);
        } else if (const std::string why = camera_info_mismatch(*last_info_, camera);
                   !why.empty()) {
            ++counters_.rejected;
            report(true, why + " (" + camera_source_ + "): frame dropped");
            return;
        }
    }
    const ImageConversion bgr = image_to_bgr(image, camera.width, camera.height);
    if (!bgr.error.empty()) {
        ++counters_.rejected;
        report(true, image_sub_.getTopic() + ": " + bgr.error + ": frame dropped");
        return;
    }
    if (!mounting_frame_ || *mounting_frame_ != image.header.frame_id)
        resolve_mounting(image.header.frame_id);
    const RangeScan& scan = scanner_->scan(bgr.bgr, image.header.stamp.toSec());
    const std::string frame = scan_frame(image.header.frame_id);
    scan_pub_.publish(to_laser_scan(scan, image.header.stamp, frame));
    ++counters_.published;
    if (map_pub_ && map_pub_.getNumSubscribers() > 0)
        map_pub_.publish(to_occupancy_grid(io::local_grid(scan, settings_.local_map_resolution_m),
                                           image.header.stamp, frame));
    if (counters_.latency_ms.size() < 1000000) {
        counters_.latency_ms.push_back((::ros::Time::now() - receipt).toSec() * 1e3);
        counters_.cpu_ms.push_back(thread_cpu_ms() - cpu0);
    }
}

std::string ScanNode::summary() const {
    std::ostringstream s;
    const auto& l = counters_.latency_ms;
    s << "monoscan_node: scanned " << counters_.published << " of " << counters_.received
      << " frames taken (" << counters_.rejected << " refused)";
    if (!l.empty())
        s << "; latency from receipt to publication: median " << percentile(l, 0.5) << " ms, 90% "
          << percentile(l, 0.9) << " ms, max " << *std::max_element(l.begin(), l.end())
          << " ms; CPU time per frame: median " << percentile(counters_.cpu_ms, 0.5) << " ms, 90% "
          << percentile(counters_.cpu_ms, 0.9) << " ms";
    return s.str();
}

}  // namespace monoscan::ros1
