#include "ros1/messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace monoscan::ros1 {

sensor_msgs::LaserScan to_laser_scan(const RangeScan& scan, const ::ros::Time& stamp,
                                     const std::string& frame_id) {
    scan.validate();
    if (scan.size() == 0) throw std::invalid_argument("to_laser_scan: the scan has no beams");
    sensor_msgs::LaserScan m;
    m.header.stamp = stamp;
    m.header.frame_id = frame_id;
    const auto n = scan.size();
    m.angle_min = static_cast<float>(scan.angle_min);
    m.angle_max = static_cast<float>(scan.angle_max());
    // REP 117 readers compute beam i's angle as angle_min + i * angle_increment and expect it
    // to end at angle_max: the increment is taken from the float limits so the two agree.
    m.angle_increment = n > 1 ? (m.angle_max - m.angle_min) / static_cast<float>(n - 1) : 0.0f;
    m.time_increment = 0.0f;  // every beam of a camera scan is seen at the same instant
    m.scan_time = 0.0f;
    m.range_min = static_cast<float>(scan.range_min);
    m.range_max = static_cast<float>(scan.range_max);
    m.ranges = scan.ranges;  // +inf and NaN as RangeScan has them (REP 117)
    m.intensities.assign(n, std::numeric_limits<float>::quiet_NaN());
    for (std::size_t i = 0; i < std::min(n, scan.sigmas.size()); ++i)
        m.intensities[i] = scan.sigmas[i];
    return m;
}

RangeScan from_laser_scan(const sensor_msgs::LaserScan& message) {
    const auto finite = [](float v) { return std::isfinite(v); };
    if (message.ranges.empty()) throw std::invalid_argument("LaserScan with no beams");
    if (!finite(message.angle_min) || !finite(message.angle_increment) ||
        !finite(message.range_min) || !finite(message.range_max))
        throw std::invalid_argument("LaserScan with non-finite angles or range limits");
    if (message.range_min < 0 || message.range_max <= message.range_min)
        throw std::invalid_argument("LaserScan with range_max " +
                                    std::to_string(message.range_max) + " not above range_min " +
                                    std::to_string(message.range_min));
    RangeScan s;
    s.stamp = message.header.stamp.toSec();
    s.angle_min = message.angle_min;
    s.angle_increment = message.angle_increment;
    s.range_min = message.range_min;
    s.range_max = message.range_max;
    s.ranges = message.ranges;
    return s;
}

namespace {
ImageConversion failed(std::string why) { return {cv::Mat(), std::move(why)}; }
}  // namespace

ImageConversion image_to_bgr(const sensor_msgs::Image& message) {
    const std::string& enc = message.encoding;
    int channels = 0, code = -1;  // code: cv::cvtColor code to BGR, -1 = already BGR
    if (enc == "bgr8") {
        channels = 3;
    } else if (enc == "rgb8") {
        channels = 3, code = cv::COLOR_RGB2BGR;
    } else if (enc == "bgra8") {
        channels = 4, code = cv::COLOR_BGRA2BGR;
    } else if (enc == "rgba8") {
        channels = 4, code = cv::COLOR_RGBA2BGR;
    } else if (enc == "mono8" || enc == "8UC1") {
        channels = 1, code = cv::COLOR_GRAY2BGR;
    } else {
        return failed("image encoding '" + enc +
                      "' is not taken (bgr8, rgb8, bgra8, rgba8 or mono8)");
    }
    if (message.width == 0 || message.height == 0) return failed("image of size 0");
    const std::size_t row_bytes = static_cast<std::size_t>(message.width) * channels;
    if (message.step < row_bytes)
        return failed("image step " + std::to_string(message.step) + " is below width x " +
                      std::to_string(channels) + " bytes (" + std::to_string(row_bytes) + ")");
    if (message.data.size() < static_cast<std::size_t>(message.step) * message.height)
        return failed("image data of " + std::to_string(message.data.size()) +
                      " bytes is shorter than step x height");
    // The message's buffer wrapped, then copied (converted) into a Mat of its own.
    const cv::Mat wrapped(static_cast<int>(message.height), static_cast<int>(message.width),
                          CV_8UC(channels), const_cast<std::uint8_t*>(message.data.data()),
                          message.step);
    ImageConversion out;
    if (code < 0)
        out.bgr = wrapped.clone();
    else
        cv::cvtColor(wrapped, out.bgr, code);
    return out;
}

ImageConversion image_to_bgr(const sensor_msgs::Image& message, int width, int height) {
    if (static_cast<int>(message.width) != width || static_cast<int>(message.height) != height)
        return failed("image is " + std::to_string(message.width) + "x" +
                      std::to_string(message.height) + ", the model's camera is " +
                      std::to_string(width) + "x" + std::to_string(height));
    return image_to_bgr(message);
}

sensor_msgs::Image to_image_message(const cv::Mat& bgr, const ::ros::Time& stamp,
                                    const std::string& frame_id) {
    if (bgr.type() != CV_8UC3) throw std::invalid_argument("to_image_message: not CV_8UC3");
    sensor_msgs::Image m;
    m.header.stamp = stamp;
    m.header.frame_id = frame_id;
    m.width = static_cast<std::uint32_t>(bgr.cols);
    m.height = static_cast<std::uint32_t>(bgr.rows);
    m.encoding = "bgr8";
    m.is_bigendian = 0;
    m.step = static_cast<std::uint32_t>(bgr.cols * 3);
    m.data.resize(static_cast<std::size_t>(m.step) * m.height);
    for (int r = 0; r < bgr.rows; ++r)
        std::memcpy(m.data.data() + static_cast<std::size_t>(r) * m.step, bgr.ptr(r), m.step);
    return m;
}

sensor_msgs::CameraInfo to_camera_info(const CameraModel& camera, const ::ros::Time& stamp,
                                       const std::string& frame_id) {
    sensor_msgs::CameraInfo m;
    m.header.stamp = stamp;
    m.header.frame_id = frame_id;
    m.width = static_cast<std::uint32_t>(camera.width);
    m.height = static_cast<std::uint32_t>(camera.height);
    m.distortion_model = "plumb_bob";
    m.D.assign(camera.distortion.begin(), camera.distortion.end());
    m.K = {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
    m.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    m.P = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};
    return m;
}

std::string camera_info_mismatch(const sensor_msgs::CameraInfo& info, const CameraModel& camera) {
    if (static_cast<int>(info.width) != camera.width ||
        static_cast<int>(info.height) != camera.height)
        return "camera_info is " + std::to_string(info.width) + "x" + std::to_string(info.height) +
               ", the model's camera is " + std::to_string(camera.width) + "x" +
               std::to_string(camera.height);
    const double k[4] = {info.K[0], info.K[4], info.K[2], info.K[5]};
    const double c[4] = {camera.fx, camera.fy, camera.cx, camera.cy};
    const char* names[4] = {"fx", "fy", "cx", "cy"};
    for (int i = 0; i < 4; ++i)
        if (!(std::abs(k[i] - c[i]) <= 0.5))
            return std::string("camera_info ") + names[i] + " " + std::to_string(k[i]) +
                   " differs from the camera's " + std::to_string(c[i]);
    for (std::size_t i = 0; i < info.D.size(); ++i) {
        const double mine = i < camera.distortion.size() ? camera.distortion[i] : 0.0;
        if (!(std::abs(info.D[i] - mine) <= 1e-3))
            return "camera_info distortion term " + std::to_string(i) + " " +
                   std::to_string(info.D[i]) + " differs from the camera's " + std::to_string(mine);
    }
    return "";
}

CameraModel camera_from_info(const sensor_msgs::CameraInfo& info, const CameraMounting& mounting,
                             const std::string& source) {
    if (!info.distortion_model.empty() && info.distortion_model != "plumb_bob" &&
        info.distortion_model != "rational_polynomial")
        throw Error(source, 0,
                    "camera_info distortion model '" + info.distortion_model +
                        "' is not taken (plumb_bob, rational_polynomial)");
    const auto& K = info.K;
    if (K[1] != 0.0 || K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0)
        throw Error(source, 0, "camera_info K is not a pinhole matrix with zero skew");
    for (std::size_t i = 5; i < info.D.size(); ++i)
        if (info.D[i] != 0.0)
            throw Error(source, 0,
                        "camera_info distortion term " + std::to_string(i) +
                            " is not 0 (monoscan models 5 terms: k1 k2 p1 p2 k3)");
    CameraModel camera;
    camera.width = static_cast<int>(info.width);
    camera.height = static_cast<int>(info.height);
    camera.fx = K[0];
    camera.fy = K[4];
    camera.cx = K[2];
    camera.cy = K[5];
    camera.distortion = {};
    for (std::size_t i = 0; i < std::min<std::size_t>(5, info.D.size()); ++i)
        camera.distortion[i] = info.D[i];
    camera.mounting = mounting;
    try {
        camera.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(source, 0, std::string("camera_info: ") + e.what());
    }
    return camera;
}

CameraMounting mounting_from_transform(const Eigen::Isometry3d& T_base_optical) {
    // CameraModel: R_robot_camera = Rz(yaw) * Ry(pitch) * Rx(roll) * R_level, with R_level taking
    // optical axes to robot axes (z -> x, x -> -y, y -> -z). Undo R_level, then read the ZYX
    // Euler angles.
    Eigen::Matrix3d R_level;
    R_level << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    const Eigen::Matrix3d R = T_base_optical.linear() * R_level.transpose();
    CameraMounting m;
    m.yaw_rad = std::atan2(R(1, 0), R(0, 0));
    m.pitch_rad = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    m.roll_rad = std::atan2(R(2, 1), R(2, 2));
    m.x_m = T_base_optical.translation().x();
    m.y_m = T_base_optical.translation().y();
    m.height_m = T_base_optical.translation().z();
    return m;
}

nav_msgs::OccupancyGrid to_occupancy_grid(const io::LocalGrid& grid, const ::ros::Time& stamp,
                                          const std::string& frame_id) {
    nav_msgs::OccupancyGrid m;
    m.header.stamp = stamp;
    m.header.frame_id = frame_id;
    m.info.map_load_time = stamp;
    m.info.resolution = static_cast<float>(grid.resolution_m);
    m.info.width = static_cast<std::uint32_t>(grid.width);
    m.info.height = static_cast<std::uint32_t>(grid.height);
    m.info.origin.position.x = grid.origin_x_m;
    m.info.origin.position.y = grid.origin_y_m;
    m.info.origin.orientation.w = 1.0;
    m.data = grid.cells;
    return m;
}

Pose2 pose_from_odometry(const nav_msgs::Odometry& message) {
    const auto& q = message.pose.pose.orientation;
    const double yaw =
        std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    return {message.pose.pose.position.x, message.pose.pose.position.y, yaw};
}

nav_msgs::Odometry to_odometry(const Pose2& pose, const ::ros::Time& stamp,
                               const std::string& frame_id, const std::string& child_frame_id) {
    nav_msgs::Odometry m;
    m.header.stamp = stamp;
    m.header.frame_id = frame_id;
    m.child_frame_id = child_frame_id;
    m.pose.pose.position.x = pose.x;
    m.pose.pose.position.y = pose.y;
    m.pose.pose.orientation.z = std::sin(pose.theta / 2);
    m.pose.pose.orientation.w = std::cos(pose.theta / 2);
    return m;
}

::ros::Time to_ros_time(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0 ||
        seconds >= static_cast<double>(std::numeric_limits<std::uint32_t>::max()))
        throw std::invalid_argument("time " + std::to_string(seconds) +
                                    " s does not fit a ROS time");
    return ::ros::Time(seconds);
}

}  // namespace monoscan::ros1
