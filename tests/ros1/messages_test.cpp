// ros1/messages: each conversion against a slow obvious reference or by its round trip.

#include "ros1/messages.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace monoscan::ros1 {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

RangeScan sample_scan(std::size_t n) {
    RangeScan s;
    s.stamp = 12.25;
    s.angle_min = -0.55;
    s.angle_increment = 1.1 / static_cast<double>(n - 1);
    s.range_min = 0.2;
    s.range_max = 5.0;
    for (std::size_t i = 0; i < n; ++i) {
        s.ranges.push_back(i % 5 == 0   ? kInf
                           : i % 7 == 0 ? kNaN
                                        : 0.5f + 0.01f * static_cast<float>(i));
        s.sigmas.push_back(std::isfinite(s.ranges.back()) ? 0.02f * static_cast<float>(i) : kNaN);
    }
    return s;
}

TEST(LaserScan, HasTheFieldsRep117ReadersExpect) {
    for (const std::size_t n : {2u, 31u, 640u}) {
        const RangeScan s = sample_scan(n);
        const auto m = to_laser_scan(s, ::ros::Time(12, 250000000), "base_link");
        EXPECT_EQ(m.header.stamp, ::ros::Time(12, 250000000));
        EXPECT_EQ(m.header.frame_id, "base_link");
        ASSERT_EQ(m.ranges.size(), n);
        ASSERT_EQ(m.intensities.size(), n);
        EXPECT_FLOAT_EQ(m.angle_min, static_cast<float>(s.angle_min));
        EXPECT_NEAR(m.angle_max, s.angle_min + static_cast<double>(n - 1) * s.angle_increment,
                    1e-6);
        // The increment is exactly what a reader computes from the limits.
        EXPECT_EQ(m.angle_increment, (m.angle_max - m.angle_min) / static_cast<float>(n - 1));
        EXPECT_FLOAT_EQ(m.range_min, 0.2f);
        EXPECT_FLOAT_EQ(m.range_max, 5.0f);
        EXPECT_EQ(m.time_increment, 0.0f);
        for (std::size_t i = 0; i < n; ++i) {
            if (std::isnan(s.ranges[i]))
                EXPECT_TRUE(std::isnan(m.ranges[i])) << i;
            else
                EXPECT_EQ(m.ranges[i], s.ranges[i]) << i;  // +inf stays +inf
            if (std::isnan(s.sigmas[i]))
                EXPECT_TRUE(std::isnan(m.intensities[i])) << i;
            else
                EXPECT_EQ(m.intensities[i], s.sigmas[i]) << i;
        }
    }
}

TEST(LaserScan, RoundTripsAndRefusesBadMessages) {
    const RangeScan s = sample_scan(41);
    const RangeScan back = from_laser_scan(to_laser_scan(s, ::ros::Time(12.25), "f"));
    EXPECT_DOUBLE_EQ(back.stamp, 12.25);
    EXPECT_NEAR(back.angle_min, s.angle_min, 1e-6);
    EXPECT_NEAR(back.angle_increment, s.angle_increment, 1e-6);
    ASSERT_EQ(back.size(), s.size());
    EXPECT_TRUE(back.sigmas.empty());
    EXPECT_TRUE(std::isinf(back.ranges[0]));
    EXPECT_TRUE(std::isnan(back.ranges[7]));
    sensor_msgs::LaserScan empty;
    EXPECT_THROW(from_laser_scan(empty), std::invalid_argument);
    auto bad = to_laser_scan(s, ::ros::Time(1), "f");
    bad.range_max = bad.range_min;
    EXPECT_THROW(from_laser_scan(bad), std::invalid_argument);
    EXPECT_THROW(to_laser_scan(RangeScan{}, ::ros::Time(1), "f"), std::invalid_argument);
}

cv::Mat random_bgr(int w, int h, unsigned seed) {
    cv::Mat m(h, w, CV_8UC3);
    cv::RNG rng(seed);
    rng.fill(m, cv::RNG::UNIFORM, 0, 256);
    return m;
}

TEST(Image, EveryEncodingGivesTheSameBgrAsOpenCv) {
    const cv::Mat bgr = random_bgr(17, 9, 3);
    const auto msg = to_image_message(bgr, ::ros::Time(2), "cam");
    EXPECT_EQ(msg.encoding, "bgr8");
    EXPECT_EQ(msg.step, 17u * 3u);
    const auto back = image_to_bgr(msg, 17, 9);
    ASSERT_EQ(back.error, "");
    EXPECT_EQ(cv::norm(back.bgr, bgr, cv::NORM_INF), 0.0);

    const auto as = [&](int code, const char* encoding, int channels, int padding) {
        cv::Mat other;
        cv::cvtColor(bgr, other, code);
        sensor_msgs::Image m;
        m.width = 17, m.height = 9, m.encoding = encoding;
        m.step = static_cast<std::uint32_t>(17 * channels + padding);  // rows may be padded
        m.data.assign(static_cast<std::size_t>(m.step) * 9, 0);
        for (int r = 0; r < 9; ++r)
            std::copy(other.ptr(r), other.ptr(r) + 17 * channels, m.data.begin() + r * m.step);
        return m;
    };
    cv::Mat expect_grey;
    cv::cvtColor(bgr, expect_grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(expect_grey, expect_grey, cv::COLOR_GRAY2BGR);
    const auto rgb = image_to_bgr(as(cv::COLOR_BGR2RGB, "rgb8", 3, 5), 17, 9);
    const auto rgba = image_to_bgr(as(cv::COLOR_BGR2RGBA, "rgba8", 4, 0), 17, 9);
    const auto bgra = image_to_bgr(as(cv::COLOR_BGR2BGRA, "bgra8", 4, 3), 17, 9);
    const auto mono = image_to_bgr(as(cv::COLOR_BGR2GRAY, "mono8", 1, 1), 17, 9);
    for (const auto* c : {&rgb, &rgba, &bgra}) {
        ASSERT_EQ(c->error, "");
        EXPECT_EQ(cv::norm(c->bgr, bgr, cv::NORM_INF), 0.0);
    }
    ASSERT_EQ(mono.error, "");
    EXPECT_EQ(cv::norm(mono.bgr, expect_grey, cv::NORM_INF), 0.0);
}

TEST(Image, BadImagesAreRefusedWithTheReason) {
    auto msg = to_image_message(random_bgr(8, 6, 1), ::ros::Time(2), "cam");
    EXPECT_NE(image_to_bgr(msg, 640, 480).error.find("image is 8x6, the model's camera is 640x480"),
              std::string::npos);
    auto mono16 = msg;
    mono16.encoding = "mono16";
    EXPECT_NE(image_to_bgr(mono16, 8, 6).error.find("encoding 'mono16'"), std::string::npos);
    auto truncated = msg;
    truncated.data.resize(10);
    EXPECT_NE(image_to_bgr(truncated, 8, 6).error.find("shorter"), std::string::npos);
    auto narrow = msg;
    narrow.step = 5;
    EXPECT_NE(image_to_bgr(narrow, 8, 6).error.find("step"), std::string::npos);
    EXPECT_TRUE(image_to_bgr(narrow, 8, 6).bgr.empty());
}

TEST(CameraInfo, RoundTripsAndNamesWhatDiffers) {
    CameraModel cam;
    cam.width = 320, cam.height = 240, cam.fx = 260, cam.fy = 261, cam.cx = 159.5, cam.cy = 119;
    cam.distortion = {0.1, -0.05, 0.001, 0.002, 0.01};
    const auto info = to_camera_info(cam, ::ros::Time(3), "cam");
    EXPECT_EQ(camera_info_mismatch(info, cam), "");
    const CameraModel back = camera_from_info(info, cam.mounting, "bag");
    EXPECT_EQ(back.width, 320);
    EXPECT_DOUBLE_EQ(back.fy, 261);
    EXPECT_DOUBLE_EQ(back.cy, 119);
    EXPECT_EQ(back.distortion, cam.distortion);
    auto other = info;
    other.K[2] += 2.0;
    EXPECT_NE(camera_info_mismatch(other, cam).find("cx"), std::string::npos);
    other = info;
    other.width = 640;
    EXPECT_NE(camera_info_mismatch(other, cam).find("640x240"), std::string::npos);
    other = info;
    other.D[0] = 0.3;
    EXPECT_NE(camera_info_mismatch(other, cam).find("distortion term 0"), std::string::npos);
    other = info;
    other.distortion_model = "equidistant";
    EXPECT_THROW(camera_from_info(other, cam.mounting, "bag"), Error);
    other = info;
    other.K[0] = 0;
    EXPECT_THROW(camera_from_info(other, cam.mounting, "bag"), Error);
}

TEST(Mounting, FromTransformUndoesTheCameraModelsTransform) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        CameraModel cam;
        cam.mounting.height_m = 0.2 + 0.5 * (u(rng) + 1);
        cam.mounting.pitch_rad = 0.8 * u(rng);
        cam.mounting.roll_rad = 0.3 * u(rng);
        cam.mounting.yaw_rad = 3.0 * u(rng);
        cam.mounting.x_m = u(rng);
        cam.mounting.y_m = u(rng);
        const CameraMounting m = mounting_from_transform(cam.T_robot_camera());
        EXPECT_NEAR(m.height_m, cam.mounting.height_m, 1e-9);
        EXPECT_NEAR(m.pitch_rad, cam.mounting.pitch_rad, 1e-9);
        EXPECT_NEAR(m.roll_rad, cam.mounting.roll_rad, 1e-9);
        EXPECT_NEAR(m.yaw_rad, cam.mounting.yaw_rad, 1e-9);
        EXPECT_NEAR(m.x_m, cam.mounting.x_m, 1e-9);
        EXPECT_NEAR(m.y_m, cam.mounting.y_m, 1e-9);
    }
}

TEST(Odometry, RoundTripsThePlanarPose) {
    for (const double theta : {0.0, 1.0, -2.5, 3.1}) {
        const Pose2 p(1.5, -2.0, theta);
        const Pose2 q = pose_from_odometry(to_odometry(p, ::ros::Time(1), "odom", "base_link"));
        EXPECT_NEAR(q.x, 1.5, 1e-12);
        EXPECT_NEAR(q.y, -2.0, 1e-12);
        EXPECT_NEAR(normalize_angle(q.theta - theta), 0.0, 1e-12);
    }
}

TEST(LocalMap, OneScanMarksItsHitsAndClearsInFront) {
    RangeScan s;
    s.angle_min = -0.1;
    s.angle_increment = 0.01;
    s.range_max = 3.0;
    s.ranges.assign(21, 2.0f);
    s.sigmas.assign(21, 0.01f);
    const auto m = to_occupancy_grid(io::local_grid(s, 0.05), ::ros::Time(4), "base_link");
    ASSERT_EQ(m.data.size(), static_cast<std::size_t>(m.info.width) * m.info.height);
    const auto at = [&](double x, double y) {
        const int cx = static_cast<int>(std::floor((x - m.info.origin.position.x) / 0.05));
        const int cy = static_cast<int>(std::floor((y - m.info.origin.position.y) / 0.05));
        return static_cast<int>(m.data[static_cast<std::size_t>(cy) * m.info.width + cx]);
    };
    EXPECT_GT(at(2.02, 0.0), 50);  // the obstacle
    EXPECT_LT(at(1.0, 0.0), 50);   // seen free
    EXPECT_GE(at(1.0, 0.0), 0);
    EXPECT_EQ(at(-1.0, 0.0), -1);  // behind the camera: never observed
    EXPECT_EQ(m.header.frame_id, "base_link");
    EXPECT_FLOAT_EQ(m.info.resolution, 0.05f);
}

TEST(Time, RefusesWhatRosTimeCannotHold) {
    EXPECT_EQ(to_ros_time(1.5), ::ros::Time(1, 500000000));
    EXPECT_THROW(to_ros_time(-1.0), std::invalid_argument);
    EXPECT_THROW(to_ros_time(std::nan("")), std::invalid_argument);
    EXPECT_THROW(to_ros_time(1e12), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::ros1
