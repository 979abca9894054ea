// `monoscan import rosbag`: the images, camera_info, odometry and laser scans of a ROS 1 bag as
// a dataset folder (built with MONOSCAN_WITH_ROS; the bag is read by src/ros1/bag_io).
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "import_common.hpp"
#include "importers.hpp"
#include "io/carmen.hpp"
#include "io/dataset.hpp"
#include "io/progress.hpp"
#include "io/scan_service.hpp"
#include "io/text.hpp"
#include "ros1/bag_io.hpp"
#include "slam/odometry_source.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;
using namespace import_detail;

namespace {
/// "" when the two cameras have the same size and intrinsics (within 0.5 px), else what differs.
std::string intrinsics_difference(const CameraModel& a, const CameraModel& b) {
    if (a.width != b.width || a.height != b.height)
        return std::to_string(a.width) + "x" + std::to_string(a.height) + " against " +
               std::to_string(b.width) + "x" + std::to_string(b.height);
    const double d = std::max({std::abs(a.fx - b.fx), std::abs(a.fy - b.fy), std::abs(a.cx - b.cx),
                               std::abs(a.cy - b.cy)});
    return d <= 0.5 ? ""
                    : "focal length or principal point differ by " + io::format_number(d) + " px";
}

/// The odometry at each of `at` where it lies inside the odometry's time span (no
/// extrapolation), else nullopt.
std::vector<std::optional<Pose2>> odometry_at(const ros1::BagMetadata& m,
                                              const std::vector<double>& at) {
    std::vector<std::optional<Pose2>> out(at.size());
    if (m.odom_stamps.empty()) return out;
    const auto poses = slam::interpolate_poses(m.odom_stamps, m.odom_poses, at);
    for (std::size_t i = 0; i < at.size(); ++i)
        if (at[i] >= m.odom_stamps.front() && at[i] <= m.odom_stamps.back()) out[i] = poses[i];
    return out;
}
}  // namespace

ImportReport import_rosbag(const RosbagImportOptions& o, bool quiet) {
    if (o.image_topic.empty()) throw UsageError("--image-topic is required");
    if (o.camera.empty() && o.camera_info_topic.empty())
        throw UsageError("give --camera (camera YAML) or --camera-info-topic for the intrinsics");
    if (!(o.range_max_m > 0 && std::isfinite(o.range_max_m)))
        throw UsageError("--range-max must be a positive number of metres");
    ros1::BagTopics topics{o.image_topic, o.camera_info_topic, o.odom_topic, o.scan_topic};
    const ros1::BagMetadata meta = ros1::read_bag_metadata(o.bag, topics);
    ImportReport report;
    CameraModel cam;
    std::string camera_source;
    if (!o.camera.empty()) {
        cam = io::read_camera_file(o.camera);
        camera_source = o.camera.string();
        if (meta.camera_info) {
            const std::string diff = intrinsics_difference(cam, *meta.camera_info);
            if (!diff.empty())
                report.warnings.push_back(o.camera.string() + " and " + o.camera_info_topic +
                                          " disagree (" + diff + "); using " + o.camera.string());
        }
    } else {
        cam = *meta.camera_info;
        camera_source = o.bag.string() + " (" + o.camera_info_topic + ")";
        report.warnings.push_back(
            "no --camera: the mounting is CameraMounting's default (height " +
            io::format_number(cam.mounting.height_m) +
            " m, level); give a camera YAML with mount keys, or run `monoscan mount`");
    }

    io::StagedDataset staged(o.out);
    io::Dataset d = new_dataset(staged, "rosbag " + o.bag.filename().string(), cam, o.range_max_m);
    io::Progress progress("import", meta.images, quiet);
    double last_stamp = -1.0;
    std::size_t out_of_order = 0;
    ros1::for_each_bag_image(
        o.bag, o.image_topic, [&](std::size_t k, double stamp, const cv::Mat& bgr) {
            if (bgr.cols != cam.width || bgr.rows != cam.height)
                throw Error(o.bag.string(), 0,
                            o.image_topic + " message " + std::to_string(k) + " is " +
                                std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                                ", the camera (" + camera_source + ") is " +
                                std::to_string(cam.width) + "x" + std::to_string(cam.height));
            io::FrameRecord rec = write_frame_image(d, bgr, static_cast<int>(d.frames.size()));
            rec.stamp = stamp;
            out_of_order += stamp < last_stamp;
            last_stamp = stamp;
            d.frames.push_back(rec);
            progress.tick();
        });
    progress.finish();

    std::vector<double> stamps;
    for (const auto& f : d.frames) stamps.push_back(f.stamp);
    const auto odom = odometry_at(meta, stamps);
    std::size_t with_odom = 0;
    for (std::size_t i = 0; i < d.frames.size(); ++i) {
        d.frames[i].odom = odom[i];
        with_odom += odom[i].has_value();
    }
    if (!o.odom_topic.empty() && with_odom < d.frames.size())
        report.warnings.push_back(std::to_string(d.frames.size() - with_odom) +
                                  " frames lie outside the odometry's time span: no odometry");
    if (out_of_order > 0)
        report.warnings.push_back(std::to_string(out_of_order) +
                                  " images are stamped before the image preceding them");

    if (!meta.scans.empty()) {
        // The laser log: each scan with the odometry at its stamp (the laser at the robot's
        // origin: a bag does not say where the laser is mounted without its tf).
        std::vector<double> scan_stamps;
        for (const auto& s : meta.scans) scan_stamps.push_back(s.stamp);
        const auto scan_odom = odometry_at(meta, scan_stamps);
        io::CarmenLog log;
        for (std::size_t i = 0; i < meta.scans.size(); ++i) {
            io::CarmenLaser laser;
            laser.scan = meta.scans[i];
            laser.laser_pose = laser.robot_pose = scan_odom[i].value_or(Pose2{});
            laser.host = "rosbag";
            laser.logger_timestamp = meta.scans[i].stamp;
            log.lasers.push_back(laser);
        }
        d.info.laser_log = "laser.carmen";
        try {
            io::write_carmen(d.resolve(d.info.laser_log), log);
        } catch (const std::invalid_argument& e) {
            throw Error(o.bag.string(), 0, o.scan_topic + ": " + e.what());
        }
    }
    io::write_dataset(d);
    staged.commit();
    report.frames = static_cast<int>(d.frames.size());
    report.camera = cam;
    std::ostringstream note;
    note << o.bag.filename().string() << ": " << d.frames.size() << " images on " << o.image_topic;
    if (!o.odom_topic.empty())
        note << ", " << meta.odom_stamps.size() << " odometry messages (" << with_odom
             << " frames with odometry)";
    if (!o.scan_topic.empty()) note << ", " << meta.scans.size() << " laser scans -> laser.carmen";
    report.notes.push_back(note.str());
    return report;
}

}  // namespace monoscan::cli
