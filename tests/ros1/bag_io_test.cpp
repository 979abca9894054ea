// Bags: a dataset written as a bag (ros1/bag_io) and read back with `monoscan import rosbag`
// gives the same images, stamps and odometry; odometry at other times is interpolated to the
// image stamps; a LaserScan topic becomes the laser log; a bag without the topic is one line.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <opencv2/core.hpp>

#include "io/atomic_file.hpp"
#include "io/carmen.hpp"
#include "io/dataset.hpp"
#include "io/frame_data.hpp"
#include "ros1/bag_io.hpp"
#include "ros1/messages.hpp"

namespace monoscan::ros1 {
namespace {
namespace fs = std::filesystem;

struct Cmd {
    int code = -1;
    std::string out, err;
};
std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
/// This process's scratch folder, removed when the process ends.
const fs::path& work() {
    struct Scratch {
        fs::path path =
            fs::temp_directory_path() / ("monoscan_bag_test_" + std::to_string(::getpid()));
        Scratch() {
            fs::remove_all(path);
            fs::create_directories(path);
        }
        ~Scratch() {
            std::error_code ignored;
            fs::remove_all(path, ignored);
        }
    };
    static const Scratch scratch;
    return scratch.path;
}
Cmd monoscan(const std::string& args) {
    const fs::path out = work() / "stdout.txt", err = work() / "stderr.txt";
    const std::string cmd = "'" + std::string(MONOSCAN_BIN) + "' -q " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

/// A small dataset of noise images (every pixel matters) with odometry on every frame.
io::Dataset noise_dataset(const fs::path& root, int frames) {
    io::Dataset d;
    d.root = root;
    d.info.name = "noise";
    d.info.camera.width = 64;
    d.info.camera.height = 48;
    d.info.camera.fx = d.info.camera.fy = 50;
    d.info.camera.cx = 31.5;
    d.info.camera.cy = 23.5;
    d.info.camera.mounting.pitch_rad = 0.3;
    cv::RNG rng(5);
    for (int i = 0; i < frames; ++i) {
        cv::Mat bgr(48, 64, CV_8UC3);
        rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);
        io::FrameRecord rec;
        rec.index = i;
        rec.stamp = 0.125 * i;  // the first at 0: a bag cannot record at time 0
        rec.image = "images/" + io::frame_file_name(i, ".png");
        io::write_image_atomic(d.resolve(rec.image), bgr);
        rec.odom = Pose2(0.1 * i, -0.05 * i * i, 0.3 * i - 1.0);
        d.frames.push_back(rec);
    }
    io::write_dataset(d);
    return d;
}

TEST(Bag, DatasetWrittenAsBagImportsBackTheSame) {
    const io::Dataset d = noise_dataset(work() / "noise", 5);
    const fs::path bag = work() / "noise.bag";
    write_dataset_bag(d, bag, {"/cam/image_raw", "/cam/camera_info", "/odom", ""}, "cam");
    const Cmd r = monoscan("import rosbag --bag '" + bag.string() +
                           "' --image-topic /cam/image_raw --camera-info-topic /cam/camera_info "
                           "--odom-topic /odom --out '" +
                           (work() / "back").string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const io::Dataset back = io::read_dataset(work() / "back");
    ASSERT_EQ(back.frames.size(), d.frames.size());
    EXPECT_EQ(back.info.camera.width, 64);
    EXPECT_DOUBLE_EQ(back.info.camera.fx, 50);
    EXPECT_DOUBLE_EQ(back.info.camera.cy, 23.5);
    for (std::size_t i = 0; i < d.frames.size(); ++i) {
        const auto& a = d.frames[i];
        const auto& b = back.frames[i];
        EXPECT_NEAR(b.stamp, a.stamp, 1e-9) << i;
        const cv::Mat ia = io::load_frame_image(d, a), ib = io::load_frame_image(back, b);
        EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0.0) << "frame " << i;
        ASSERT_TRUE(b.odom.has_value()) << i;
        EXPECT_NEAR(b.odom->x, a.odom->x, 1e-9);
        EXPECT_NEAR(b.odom->y, a.odom->y, 1e-9);
        EXPECT_NEAR(normalize_angle(b.odom->theta - a.odom->theta), 0.0, 1e-9);
    }
    EXPECT_TRUE(back.info.laser_log.empty());
    // Without a camera YAML the mounting is a default: the import says so.
    EXPECT_NE(r.err.find("mounting"), std::string::npos) << r.err;
}

TEST(Bag, OdometryIsInterpolatedToImageStampsAndScansBecomeTheLaserLog) {
    const fs::path bag = work() / "robot.bag";
    {
        rosbag::Bag b(bag.string(), rosbag::bagmode::Write);
        const cv::Mat grey(48, 64, CV_8UC3, cv::Scalar(40, 80, 120));
        for (int k = 0; k < 3; ++k) {  // images at 10.0, 10.1, 10.2
            const ::ros::Time t(10.0 + 0.1 * k);
            b.write("/camera/image", t, to_image_message(grey, t, "cam"));
        }
        for (int k = 0; k < 6; ++k) {  // odometry at 9.95, 10.00, ...: x = t - 9.95, theta = t
            const double t = 9.95 + 0.05 * k;
            b.write("/odom", ::ros::Time(t),
                    to_odometry(Pose2(t - 9.95, 2.0, 0.5 * (t - 9.95)), ::ros::Time(t), "odom",
                                "base_link"));
        }
        for (int k = 0; k < 4; ++k) {
            sensor_msgs::LaserScan s;
            s.header.stamp = ::ros::Time(10.02 + 0.05 * k);
            s.angle_min = -1.5f;
            s.angle_max = 1.5f;
            s.angle_increment = 3.0f / 30;
            s.range_min = 0.1f;
            s.range_max = 8.0f;
            for (int i = 0; i < 31; ++i)
                s.ranges.push_back(1.0f + 0.125f * static_cast<float>(i + k));
            b.write("/scan", s.header.stamp, s);
        }
    }
    const fs::path camera = work() / "camera.yaml";
    {
        std::ofstream(camera)
            << "image_width: 64\nimage_height: 48\ncamera_matrix: [50, 0, 31.5, 0, "
               "50, 23.5, 0, 0, 1]\ndistortion_coefficients: [0, 0, 0, 0, 0]\n"
               "mount_height_m: 0.4\nmount_pitch_deg: 20\n";
    }
    const Cmd r = monoscan("import rosbag --bag '" + bag.string() +
                           "' --image-topic /camera/image --odom-topic /odom --scan-topic /scan "
                           "--camera '" +
                           camera.string() + "' --out '" + (work() / "robot").string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const io::Dataset d = io::read_dataset(work() / "robot");
    ASSERT_EQ(d.frames.size(), 3u);
    EXPECT_NEAR(d.info.camera.mounting.height_m, 0.4, 1e-12);
    for (int k = 0; k < 3; ++k) {
        const auto& f = d.frames[static_cast<std::size_t>(k)];
        EXPECT_NEAR(f.stamp, 10.0 + 0.1 * k, 1e-6);
        ASSERT_TRUE(f.odom.has_value());
        EXPECT_NEAR(f.odom->x, 0.05 + 0.1 * k, 1e-6);  // between two odometry messages
        EXPECT_NEAR(f.odom->y, 2.0, 1e-9);
        EXPECT_NEAR(f.odom->theta, 0.5 * (0.05 + 0.1 * k), 1e-6);
    }
    ASSERT_EQ(d.info.laser_log, "laser.carmen");
    const io::CarmenLog log = io::read_carmen(d.resolve(d.info.laser_log));
    ASSERT_EQ(log.lasers.size(), 4u);
    for (int k = 0; k < 4; ++k) {
        const auto& l = log.lasers[static_cast<std::size_t>(k)];
        EXPECT_NEAR(l.scan.stamp, 10.02 + 0.05 * k, 1e-5);
        ASSERT_EQ(l.scan.size(), 31u);
        EXPECT_NEAR(l.scan.ranges[3], 1.0 + 0.125 * (3 + k), 1e-3);
        EXPECT_NEAR(l.robot_pose.x, 10.02 + 0.05 * k - 9.95, 1e-5);  // odometry at the scan
    }
}

TEST(Bag, MissingTopicIsOneLineNamingTheBagAndWhatItHas) {
    const io::Dataset d = noise_dataset(work() / "small", 2);
    const fs::path bag = work() / "small.bag";
    write_dataset_bag(d, bag, {"/cam/image_raw", "", "", ""}, "cam");
    const Cmd r = monoscan("import rosbag --bag '" + bag.string() +
                           "' --image-topic /usb_cam/image --camera-info-topic /cam/info --out '" +
                           (work() / "nothing").string() + "'");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(bag.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no sensor_msgs/Image messages on topic /usb_cam/image"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("/cam/image_raw (sensor_msgs/Image)"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work() / "nothing" / "dataset.yaml"));
    // Not a bag at all.
    std::ofstream(work() / "fake.bag") << "hello";
    const Cmd fake = monoscan("import rosbag --bag '" + (work() / "fake.bag").string() +
                              "' --image-topic /a --camera-info-topic /b --out '" +
                              (work() / "nothing").string() + "'");
    EXPECT_EQ(fake.code, 1);
    EXPECT_NE(fake.err.find("not a readable bag"), std::string::npos) << fake.err;
    // Neither a camera file nor camera_info: wrong usage.
    const Cmd usage =
        monoscan("import rosbag --bag '" + bag.string() + "' --image-topic /cam/image_raw --out '" +
                 (work() / "nothing").string() + "'");
    EXPECT_EQ(usage.code, 2) << usage.err;
}

TEST(Bag, CommandsHaveHelp) {
    for (const char* cmd : {"import rosbag", "export rosbag", "scan"}) {
        const Cmd r = monoscan(std::string(cmd) + " --help");
        EXPECT_EQ(r.code, 0) << cmd << ": " << r.err;
        EXPECT_NE(r.out.find("--"), std::string::npos) << cmd;
    }
    EXPECT_NE(monoscan("scan --help").out.find("--rosbag-out"), std::string::npos);
    EXPECT_NE(monoscan("import rosbag --help").out.find("--odom-topic"), std::string::npos);
}

TEST(Bag, ExportRosbagWritesTheDatasetsFrames) {
    const io::Dataset d = noise_dataset(work() / "export", 3);
    const fs::path bag = work() / "export.bag";
    const Cmd r =
        monoscan("export rosbag --dataset '" + d.root.string() + "' --out '" + bag.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const BagMetadata m =
        read_bag_metadata(bag, {"/camera/image_raw", "/camera/camera_info", "/odom", ""});
    EXPECT_EQ(m.images, 3u);
    ASSERT_TRUE(m.camera_info.has_value());
    EXPECT_EQ(m.camera_info->width, 64);
    ASSERT_EQ(m.odom_poses.size(), 3u);
    EXPECT_NEAR(m.odom_poses[2].y, d.frames[2].odom->y, 1e-12);
    const Cmd missing = monoscan("export rosbag --dataset '" + (work() / "none").string() +
                                 "' --out '" + bag.string() + "'");
    EXPECT_EQ(missing.code, 1) << missing.err;
}

}  // namespace
}  // namespace monoscan::ros1
