#pragma once
// Importers: bring real frames into a dataset folder (docs/dataset-format.md) so that train,
// scan and eval run on them as on simulated data. One file each (import_rgbd.cpp,
// import_kitti.cpp, import_images.cpp for images and video); what they share is in
// import_common.hpp.
//  - rgbd: colour + 16-bit depth pairs (TUM RGB-D, Kinect PGM/PNG). The floor plane fitted in
//    each depth image (camera/floor_from_depth.hpp) labels floor pixels (mask) and gives that
//    frame's mounting; the dataset's mounting is the per-field median over frames. The truth
//    CSV is derived from the mask with the frame's own mounting (its true geometry). Frames in
//    which no floor plane is found are left out (and reported).
//  - kitti: KITTI road frames with their um_road_* label images (magenta road = traversable,
//    red = not road, black = unknown) and calib files (P2 intrinsics; Tr_cam_to_road gives the
//    road plane in the camera frame, hence height, pitch and roll): one for all frames, or one
//    per frame, whose truth is then derived with its own mounting (as rgbd does).
//  - images: plain images, unlabelled (for scanning), or with hand-made masks (for training and
//    evaluation).
//  - video: the frames of a video file, unlabelled (for scanning only).

#include <filesystem>
#include <string>
#include <vector>

#include "core/camera_model.hpp"

namespace monoscan::cli {

/// Files matching a shell pattern (*, ?, [..]), sorted. Throws monoscan::Error naming the
/// pattern when nothing matches.
std::vector<std::filesystem::path> expand_glob(const std::string& pattern);

struct ImportReport {
    int frames = 0;
    CameraModel camera;                 ///< as written to dataset.yaml
    std::vector<std::string> notes;     ///< one line per frame (fit quality, labelled share)
    std::vector<std::string> warnings;  ///< what looks wrong but does not stop the import
};

struct RgbdImportOptions {
    std::string color;  ///< glob
    /// Glob. When every colour and depth file name is a time (TUM RGB-D), each colour image
    /// takes the depth image nearest in time within max_time_difference_s; otherwise the two
    /// pair in sorted order and their counts must agree.
    std::string depth;
    double max_time_difference_s = 0.02;  ///< TUM's associate.py default
    /// Optional TUM trajectory (groundtruth.txt): each frame's camera pose at its time, turned
    /// into the pose of the robot below it on the floor (camera/floor_frame.hpp) as gt_pose.
    std::filesystem::path groundtruth;
    double depth_scale_m = 0.001;
    std::filesystem::path camera;  ///< OpenCV camera YAML (intrinsics)
    std::filesystem::path out;
    double floor_tolerance_m = 0.05;  ///< points within this of the plane are floor
    double range_max_m = 5.0;
};
ImportReport import_rgbd(const RgbdImportOptions& options, bool quiet);

struct KittiImportOptions {
    std::string images;  ///< glob, e.g. ".../um_0000*.png"
    std::string labels;  ///< glob of um_road_* images, same count (sorted order); "" = none
    /// One calib file for every frame, or a glob of one per image (KITTI road ships one per
    /// frame; each frame's truth then uses its own road plane, the dataset the median mounting).
    std::string calib;
    std::filesystem::path out;
    double range_max_m = 30.0;
};
ImportReport import_kitti(const KittiImportOptions& options, bool quiet);

struct ImagesImportOptions {
    std::string images;  ///< glob
    /// Optional glob of hand-made masks (255 floor, 0 obstacle, 128 unknown), one per image,
    /// paired in sorted name order; each frame's truth is derived from its mask and the camera.
    std::string masks;
    std::filesystem::path camera;
    std::filesystem::path out;
    double range_max_m = 5.0;
};
ImportReport import_images(const ImagesImportOptions& options, bool quiet);

struct VideoImportOptions {
    std::filesystem::path video;   ///< any file OpenCV's video backends read (AVI, MP4, ...)
    std::filesystem::path camera;  ///< camera YAML with intrinsics and mounting
    std::filesystem::path out;
    int every = 1;         ///< keep one frame in `every`
    double start_s = 0.0;  ///< skip the frames before this time
    int max_frames = 0;    ///< stop after this many kept frames (0: to the end)
    double range_max_m = 5.0;
};
/// Unlabelled frames of a video, for scanning; each frame's stamp is its time in the video
/// (index / frame rate).
ImportReport import_video(const VideoImportOptions& options, bool quiet);

/// `import rosbag` (built with MONOSCAN_WITH_ROS; import_rosbag.cpp, docs/ros.md): the
/// images of a bag topic as frames stamped with their header stamps, the odometry of an
/// Odometry topic interpolated to those stamps, a LaserScan topic as the dataset's laser log.
struct RosbagImportOptions {
    std::filesystem::path bag;
    std::string image_topic;        ///< sensor_msgs/Image
    std::string camera_info_topic;  ///< sensor_msgs/CameraInfo: intrinsics ("" = --camera's)
    std::string odom_topic;         ///< nav_msgs/Odometry ("" = none)
    std::string scan_topic;         ///< sensor_msgs/LaserScan ("" = none)
    std::filesystem::path camera;   ///< camera YAML: intrinsics and mounting ("" = camera_info)
    std::filesystem::path out;
    double range_max_m = 5.0;
};
ImportReport import_rosbag(const RosbagImportOptions& options, bool quiet);

}  // namespace monoscan::cli
