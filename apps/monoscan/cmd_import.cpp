// `monoscan import`: bring RGB-D frames, KITTI road frames, plain images or a video into a dataset
// folder

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "importers.hpp"

namespace monoscan::cli {
namespace {
void print(const ImportReport& r, const std::filesystem::path& out) {
    for (const auto& n : r.notes) std::cout << "  " << n << "\n";
    for (const auto& w : r.warnings) std::cerr << "monoscan: warning: " << w << "\n";
    std::cout << "imported " << r.frames << " frames -> " << out.string() << "\n";
}
}  // namespace

void register_import(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "import",
        "bring RGB-D frames, KITTI road frames, plain images or a video into a dataset folder");
    cmd->require_subcommand(1);

    auto rgbd = std::make_shared<RgbdImportOptions>();
    auto* r = cmd->add_subcommand(
        "rgbd",
        "colour + 16-bit depth pairs (TUM RGB-D, PGM/PNG): floor plane -> labels, mounting");
    r->add_option("--color", rgbd->color, "glob of colour images")->required();
    r->add_option("--depth", rgbd->depth,
                  "glob of 16-bit depth images: paired by the times in the file names (TUM), "
                  "else in sorted order (same count)")
        ->required();
    r->add_option("--groundtruth", rgbd->groundtruth,
                  "TUM trajectory (groundtruth.txt): each frame's robot pose on the floor");
    r->add_option("--max-time-difference", rgbd->max_time_difference_s,
                  "seconds between a colour image and its depth image, when paired by time")
        ->capture_default_str();
    r->add_option("--depth-scale", rgbd->depth_scale_m, "metres per depth unit (TUM: 0.0002)")
        ->required();
    r->add_option("--camera", rgbd->camera, "camera YAML (intrinsics)")->required();
    r->add_option("--out", rgbd->out, "dataset folder to write")->required();
    r->add_option("--floor-tolerance", rgbd->floor_tolerance_m,
                  "metres from the plane still called floor")
        ->capture_default_str();
    r->add_option("--range-max", rgbd->range_max_m, "metres, the dataset's range_max")
        ->capture_default_str();
    r->callback([rgbd, &global] { print(import_rgbd(*rgbd, global.quiet), rgbd->out); });

    auto kitti = std::make_shared<KittiImportOptions>();
    auto* k = cmd->add_subcommand(
        "kitti", "KITTI road frames with um_road_* labels and the calib file (P2, Tr_cam_to_road)");
    k->add_option("--images", kitti->images, "glob of colour images")->required();
    k->add_option("--labels", kitti->labels,
                  "glob of road label images (same count); without: unlabelled, for scanning");
    k->add_option("--calib", kitti->calib,
                  "KITTI calibration file, or a glob of one per image (sorted as the images)")
        ->required();
    k->add_option("--out", kitti->out, "dataset folder to write")->required();
    k->add_option("--range-max", kitti->range_max_m, "metres, the dataset's range_max")
        ->capture_default_str();
    k->callback([kitti, &global] { print(import_kitti(*kitti, global.quiet), kitti->out); });

    auto images = std::make_shared<ImagesImportOptions>();
    auto* i = cmd->add_subcommand(
        "images", "plain images (for scanning), or with hand-made masks (for training)");
    i->add_option("--images", images->images, "glob of colour images")->required();
    i->add_option("--masks", images->masks,
                  "glob of hand-made masks, one per image in name order (255 floor, 0 obstacle, "
                  "128 unknown)");
    i->add_option("--camera", images->camera, "camera YAML with intrinsics and mounting")
        ->required();
    i->add_option("--out", images->out, "dataset folder to write")->required();
    i->add_option("--range-max", images->range_max_m, "metres, the dataset's range_max")
        ->capture_default_str();
    i->callback([images, &global] { print(import_images(*images, global.quiet), images->out); });

    auto video = std::make_shared<VideoImportOptions>();
    auto* v =
        cmd->add_subcommand("video", "the frames of a video file, without labels (for scanning)");
    v->add_option("--video", video->video, "video file (any format OpenCV reads: AVI, MP4, ...)")
        ->required();
    v->add_option("--camera", video->camera, "camera YAML with intrinsics and mounting")
        ->required();
    v->add_option("--out", video->out, "dataset folder to write")->required();
    v->add_option("--every", video->every, "keep one frame in N")->capture_default_str();
    v->add_option("--start", video->start_s, "seconds into the video of the first frame")
        ->capture_default_str();
    v->add_option("--max-frames", video->max_frames, "stop after N frames (0: all)")
        ->capture_default_str();
    v->add_option("--range-max", video->range_max_m, "metres, the dataset's range_max")
        ->capture_default_str();
    v->callback([video, &global] { print(import_video(*video, global.quiet), video->out); });

#ifdef MONOSCAN_WITH_ROS
    auto bag = std::make_shared<RosbagImportOptions>();
    auto* b = cmd->add_subcommand(
        "rosbag", "a ROS 1 bag: images (+ camera_info, odometry, a LaserScan laser log)");
    b->add_option("--bag", bag->bag, "bag file")->required();
    b->add_option("--image-topic", bag->image_topic, "sensor_msgs/Image topic")->required();
    b->add_option("--camera-info-topic", bag->camera_info_topic,
                  "sensor_msgs/CameraInfo topic: the intrinsics when --camera is not given");
    b->add_option("--odom-topic", bag->odom_topic,
                  "nav_msgs/Odometry topic, interpolated to the image stamps");
    b->add_option("--scan-topic", bag->scan_topic,
                  "sensor_msgs/LaserScan topic: the dataset's laser log (laser.carmen)");
    b->add_option("--camera", bag->camera, "camera YAML with intrinsics and mounting");
    b->add_option("--out", bag->out, "dataset folder to write")->required();
    b->add_option("--range-max", bag->range_max_m, "metres, the dataset's range_max")
        ->capture_default_str();
    b->callback([bag, &global] { print(import_rosbag(*bag, global.quiet), bag->out); });
#endif
}

}  // namespace monoscan::cli
