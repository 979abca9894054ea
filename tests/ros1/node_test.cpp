// monoscan_node end to end against a real roscore (ros_master.hpp): a short simulated dataset
// played as Image + CameraInfo, its LaserScans checked against `monoscan scan` on the same
// frames; laziness, frame dropping under overload, and bad input that must not stop the node.
// The node runs at 640x480 with 640 beams, the size of the node's latency target (docs/ros.md).

#include <sys/wait.h>

#include <algorithm>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>

#include "io/dataset.hpp"
#include "io/frame_data.hpp"
#include "io/scans_jsonl.hpp"
#include "ros1/bag_io.hpp"
#include "ros1/messages.hpp"
#include "ros_master.hpp"

namespace monoscan::ros_test {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr int kBeams = 640;
const std::string kImageTopic = "/cam/image_raw", kInfoTopic = "/cam/camera_info",
                  kScanTopic = "/monoscan/scan", kOpticalFrame = "camera_optical";

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

int run(const std::string& args, const fs::path& log) {
    const std::string cmd =
        "'" + std::string(MONOSCAN_BIN) + "' -q " + args + " >'" + log.string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The scans the test receives, with a wait for one of a given stamp.
class ScanInbox {
  public:
    void on_scan(const sensor_msgs::LaserScan::ConstPtr& m) {
        const std::lock_guard lock(mutex_);
        scans_.push_back(*m);
        last_ = Clock::now();
        changed_.notify_all();
    }
    /// The scan stamped `stamp`, or nullptr after `timeout_s`.
    std::unique_ptr<sensor_msgs::LaserScan> wait_for(const ::ros::Time& stamp, double timeout_s) {
        std::unique_lock lock(mutex_);
        std::unique_ptr<sensor_msgs::LaserScan> found;
        changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
            for (const auto& s : scans_)
                if (s.header.stamp == stamp) found = std::make_unique<sensor_msgs::LaserScan>(s);
            return found != nullptr;
        });
        return found;
    }
    /// Waits until no scan has come for `quiet_s` (at most `timeout_s`); all scans so far.
    std::vector<sensor_msgs::LaserScan> settle(double quiet_s, double timeout_s) {
        const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
        for (;;) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            const std::lock_guard lock(mutex_);
            if (Clock::now() - last_ > std::chrono::duration<double>(quiet_s) ||
                Clock::now() > until)
                return scans_;
        }
    }
    void clear() {
        const std::lock_guard lock(mutex_);
        scans_.clear();
        last_ = Clock::now();
    }

  private:
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<sensor_msgs::LaserScan> scans_;
    Clock::time_point last_ = Clock::now();
};

bool wait_until(const std::function<bool()>& done, double timeout_s) {
    const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (!done()) {
        if (Clock::now() > until) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
}

class Node : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        work_ = fs::temp_directory_path() / ("monoscan_ros_test_" + std::to_string(::getpid()));
        fs::remove_all(work_);
        fs::create_directories(work_);
        const fs::path data = work_ / "lab", model = work_ / "model.yaml";
        ASSERT_EQ(run("sim --world lab --out '" + data.string() +
                          "' --frames 5 --size 640x480 --rate 10 --no-sweep --sheet-frames 0",
                      work_ / "sim.log"),
                  0)
            << slurp(work_ / "sim.log");
        ASSERT_EQ(run("train --dataset '" + data.string() +
                          "' --frames 0:2 --features paper --out '" + model.string() + "'",
                      work_ / "train.log"),
                  0)
            << slurp(work_ / "train.log");
        ASSERT_EQ(run("scan --model '" + model.string() + "' --dataset '" + data.string() +
                          "' --columns " + std::to_string(kBeams) + " --out '" +
                          (work_ / "scans").string() + "'",
                      work_ / "scan.log"),
                  0)
            << slurp(work_ / "scan.log");
        dataset_ = std::make_unique<io::Dataset>(io::read_dataset(data));
        cli_scans_ = io::read_scans_jsonl(work_ / "scans" / "scans.jsonl");

        master_ = std::make_unique<RosMaster>(work_ / "ros");
        int argc = 1;
        char name[] = "test_ros1";
        char* argv[] = {name, nullptr};
        ::ros::init(argc, argv, "monoscan_node_test",
                    ::ros::init_options::NoSigintHandler | ::ros::init_options::AnonymousName);
        master_->wait_until_up(30.0);
        nh_ = std::make_unique<::ros::NodeHandle>();
        spinner_ = std::make_unique<::ros::AsyncSpinner>(1);
        spinner_->start();
        node_log_ = work_ / "node.log";
        node_ =
            master_->spawn({MONOSCAN_NODE_BIN, "__name:=monoscan_node", "_model:=" + model.string(),
                            "_dataset:=" + data.string(), "_columns:=" + std::to_string(kBeams),
                            "_frame_id:=base_link", "_tf_timeout:=0.3", "image:=" + kImageTopic,
                            "camera_info:=" + kInfoTopic, "scan:=" + kScanTopic},
                           node_log_);
        image_pub_ = nh_->advertise<sensor_msgs::Image>(kImageTopic, 100);
        info_pub_ = nh_->advertise<sensor_msgs::CameraInfo>(kInfoTopic, 1, true);
        // The node is up when it advertises its scan topic (after loading the model).
        const bool up = wait_until(
            [] {
                ::ros::master::V_TopicInfo topics;
                ::ros::master::getTopics(topics);
                for (const auto& t : topics)
                    if (t.name == kScanTopic) return true;
                return false;
            },
            30.0);
        ASSERT_TRUE(up) << slurp(node_log_);
    }
    static void TearDownTestSuite() {
        if (node_ > 0) {
            const int status = stop_process(node_, 10.0);
            EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
                << "the node did not end cleanly on SIGINT:\n"
                << slurp(node_log_);
            std::smatch m;
            const std::string log = slurp(node_log_);
            if (std::regex_search(log, m, std::regex("scanned [^\\n]*")))
                std::cout << "[ node     ] " << m.str() << "\n";
            else
                ADD_FAILURE() << "no summary line in the node's log:\n" << log;
        }
        image_pub_.shutdown();
        info_pub_.shutdown();
        if (spinner_) spinner_->stop();
        spinner_.reset();
        nh_.reset();
        ::ros::shutdown();
        master_.reset();
        std::error_code ignored;
        fs::remove_all(work_, ignored);
    }

    static sensor_msgs::Image frame_image(std::size_t k, const ::ros::Time& stamp) {
        const auto& rec = dataset_->frames[k % dataset_->frames.size()];
        return ros1::to_image_message(io::load_frame_image(*dataset_, rec), stamp, kOpticalFrame);
    }
    static sensor_msgs::CameraInfo camera_info() {
        return ros1::to_camera_info(dataset_->info.camera, ::ros::Time::now(), kOpticalFrame);
    }
    /// Subscribes `inbox` to the scans and waits until the node has subscribed the images.
    static ::ros::Subscriber subscribe(ScanInbox& inbox) {
        // The previous test's subscriber has gone: wait until the node has let go of the images,
        // so the count below is of the new subscription, not of the one being torn down.
        EXPECT_TRUE(wait_until([] { return image_pub_.getNumSubscribers() == 0; }, 10.0));
        auto sub = nh_->subscribe(kScanTopic, 200, &ScanInbox::on_scan, &inbox);
        EXPECT_TRUE(wait_until([] { return image_pub_.getNumSubscribers() == 1; }, 10.0))
            << "the node did not subscribe to the images once the scan had a subscriber";
        return sub;
    }

    static inline fs::path work_, node_log_;
    static inline std::unique_ptr<io::Dataset> dataset_;
    static inline std::vector<io::ScanRecord> cli_scans_;
    static inline std::unique_ptr<RosMaster> master_;
    static inline std::unique_ptr<::ros::NodeHandle> nh_;
    static inline std::unique_ptr<::ros::AsyncSpinner> spinner_;
    static inline ::ros::Publisher image_pub_, info_pub_;
    static inline pid_t node_ = -1;
};

TEST_F(Node, IsLazyWithoutSubscribers) {
    // No one listens to the scans: the node has not even subscribed to the images.
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_EQ(image_pub_.getNumSubscribers(), 0u);
    EXPECT_EQ(info_pub_.getNumSubscribers(), 0u);
    ScanInbox inbox;
    {
        auto sub = subscribe(inbox);
        EXPECT_EQ(info_pub_.getNumSubscribers(), 1u);
    }  // the subscriber leaves: the node lets go of the images
    EXPECT_TRUE(wait_until([] { return image_pub_.getNumSubscribers() == 0; }, 10.0));
}

TEST_F(Node, ScansWithoutCameraInfoAndSaysSo) {
    ScanInbox inbox;
    auto sub = subscribe(inbox);
    const ::ros::Time stamp(50.0);
    image_pub_.publish(frame_image(0, stamp));
    EXPECT_NE(inbox.wait_for(stamp, 20.0), nullptr) << slurp(node_log_);
    EXPECT_NE(slurp(node_log_).find("no camera_info on " + kInfoTopic), std::string::npos)
        << slurp(node_log_);
    // No tf base_link -> camera_optical is ever published: the camera file's mounting is used.
    EXPECT_NE(slurp(node_log_).find("no tf base_link -> camera_optical"), std::string::npos)
        << slurp(node_log_);
}

TEST_F(Node, ScansEqualTheCommandLinesOnTheSameFrames) {
    ScanInbox inbox;
    auto sub = subscribe(inbox);
    info_pub_.publish(camera_info());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the latched info arrives
    std::vector<double> round_trip_ms;
    ASSERT_EQ(cli_scans_.size(), dataset_->frames.size());
    for (std::size_t k = 0; k < dataset_->frames.size(); ++k) {
        const io::ScanRecord& cli = cli_scans_[k];
        // Stamp 0 is no ROS time to wait for: shift every stamp by a constant.
        const ::ros::Time stamp(1000.0 + dataset_->frames[k].stamp);
        const auto t0 = Clock::now();
        image_pub_.publish(frame_image(k, stamp));
        const auto scan = inbox.wait_for(stamp, 20.0);
        ASSERT_NE(scan, nullptr) << "no scan for frame " << k << "\n" << slurp(node_log_);
        round_trip_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        EXPECT_EQ(scan->header.stamp, stamp);
        EXPECT_EQ(scan->header.frame_id, "base_link");
        ASSERT_EQ(scan->ranges.size(), static_cast<std::size_t>(kBeams));
        EXPECT_EQ(scan->intensities.size(), static_cast<std::size_t>(kBeams));
        EXPECT_EQ(scan->angle_increment,
                  (scan->angle_max - scan->angle_min) / static_cast<float>(kBeams - 1));
        EXPECT_NEAR(scan->angle_min, cli.scan.angle_min, 1e-6);
        EXPECT_NEAR(scan->angle_increment, cli.scan.angle_increment, 1e-6);
        EXPECT_FLOAT_EQ(scan->range_min, static_cast<float>(cli.scan.range_min));
        EXPECT_FLOAT_EQ(scan->range_max, static_cast<float>(cli.scan.range_max));
        int hits = 0;
        for (int i = 0; i < kBeams; ++i) {
            const float mine = scan->ranges[static_cast<std::size_t>(i)];
            const float theirs = cli.scan.ranges[static_cast<std::size_t>(i)];
            if (std::isnan(theirs))
                EXPECT_TRUE(std::isnan(mine)) << "frame " << k << " beam " << i;
            else
                EXPECT_EQ(mine, theirs) << "frame " << k << " beam " << i;
            hits += std::isfinite(mine);
        }
        EXPECT_GT(hits, kBeams / 10) << "frame " << k << ": the lab's walls are in view";
    }
    std::sort(round_trip_ms.begin(), round_trip_ms.end());
    std::cout << "[ latency  ] image published -> scan received, " << dataset_->info.camera.width
              << "x" << dataset_->info.camera.height << ", " << kBeams << " beams: median "
              << round_trip_ms[round_trip_ms.size() / 2] << " ms, max " << round_trip_ms.back()
              << " ms over " << round_trip_ms.size() << " frames\n";
}

TEST_F(Node, BadInputIsLoggedAndTheNodeKeepsRunning) {
    ScanInbox inbox;
    auto sub = subscribe(inbox);
    info_pub_.publish(camera_info());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto good_frame_scans = [&](double t) {
        const ::ros::Time stamp(t);
        image_pub_.publish(frame_image(1, stamp));
        return inbox.wait_for(stamp, 20.0) != nullptr;
    };
    const auto bad_frame_is_dropped = [&](sensor_msgs::Image image) {
        image_pub_.publish(image);
        return inbox.wait_for(image.header.stamp, 0.5) == nullptr;
    };
    auto mono16 = frame_image(1, ::ros::Time(200.0));
    mono16.encoding = "mono16";
    EXPECT_TRUE(bad_frame_is_dropped(mono16));
    EXPECT_TRUE(good_frame_scans(201.0));
    sensor_msgs::Image small = ros1::to_image_message(
        cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90)), ::ros::Time(202.0), kOpticalFrame);
    EXPECT_TRUE(bad_frame_is_dropped(small));
    EXPECT_TRUE(good_frame_scans(203.0));
    auto info = camera_info();
    info.K[0] += 40.0;  // another lens
    info_pub_.publish(info);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_TRUE(bad_frame_is_dropped(frame_image(1, ::ros::Time(204.0))));
    info_pub_.publish(camera_info());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_TRUE(good_frame_scans(205.0));
    const std::string log = slurp(node_log_);
    EXPECT_NE(log.find("image encoding 'mono16' is not taken"), std::string::npos) << log;
    EXPECT_NE(log.find("image is 320x240, the model's camera is 640x480"), std::string::npos)
        << log;
    EXPECT_NE(log.find("camera_info fx"), std::string::npos) << log;
}

TEST_F(Node, DropsFramesUnderOverloadNeverQueuesThem) {
    ScanInbox inbox;
    auto sub = subscribe(inbox);
    info_pub_.publish(camera_info());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    inbox.clear();
    // 40 frames as fast as they can be sent: far faster than 640-beam scans take.
    constexpr int kBurst = 40;
    std::vector<sensor_msgs::Image> burst;
    for (int k = 0; k < kBurst; ++k) burst.push_back(frame_image(k, ::ros::Time(300.0 + k)));
    for (const auto& image : burst) image_pub_.publish(image);
    // The newest frame is never the one dropped: wait for it, then for anything after it.
    EXPECT_NE(inbox.wait_for(burst.back().header.stamp, 30.0), nullptr) << slurp(node_log_);
    const auto scans = inbox.settle(0.5, 10.0);
    std::cout << "[ burst    ] " << kBurst << " frames sent at once -> " << scans.size()
              << " scans\n";
    ASSERT_GE(scans.size(), 1u);
    EXPECT_LT(scans.size(), static_cast<std::size_t>(kBurst / 2))
        << "the node scanned most of a burst it could not keep up with: frames were queued";
    for (std::size_t i = 1; i < scans.size(); ++i)
        EXPECT_GT(scans[i].header.stamp, scans[i - 1].header.stamp) << "out of order";
    EXPECT_EQ(scans.back().header.stamp, ::ros::Time(300.0 + kBurst - 1));
}

TEST_F(Node, ScanRosbagOutHoldsTheCommandsScans) {
    const fs::path bag = work_ / "scans.bag";
    ASSERT_EQ(
        run("scan --model '" + (work_ / "model.yaml").string() + "' --dataset '" +
                dataset_->root.string() + "' --columns " + std::to_string(kBeams) + " --out '" +
                (work_ / "scans2").string() + "' --rosbag-out '" + bag.string() + "'",
            work_ / "scan2.log"),
        0)
        << slurp(work_ / "scan2.log");
    const ros1::BagMetadata m = ros1::read_bag_metadata(bag, {"", "", "", "/scan"});
    ASSERT_EQ(m.scans.size(), cli_scans_.size());
    for (std::size_t k = 0; k < m.scans.size(); ++k) {
        const RangeScan& a = m.scans[k];
        const RangeScan& b = cli_scans_[k].scan;
        EXPECT_NEAR(a.stamp, b.stamp, 1e-9);
        EXPECT_NEAR(a.angle_min, b.angle_min, 1e-6);
        EXPECT_NEAR(a.angle_increment, b.angle_increment, 1e-6);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (std::isnan(b.ranges[i]))
                EXPECT_TRUE(std::isnan(a.ranges[i]));
            else
                EXPECT_EQ(a.ranges[i], b.ranges[i]);
        }
    }
}

}  // namespace
}  // namespace monoscan::ros_test
