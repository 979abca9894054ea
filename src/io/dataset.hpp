#pragma once
// Dataset folders (docs/dataset-format.md): `dataset.yaml` (camera model and mounting, scan
// limits, units, sensors) plus the frame table `frames.csv`, with images, masks, depth images
// and per-column ground truth in files beside them (paths relative to the folder).

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "camera/omni.hpp"
#include "core/camera_model.hpp"
#include "core/pose2.hpp"

namespace monoscan::io {

/// One row of frames.csv. Empty strings mean "not available for this frame".
struct FrameRecord {
    int index = 0;                 ///< 0-based position in the table
    double stamp = 0.0;            ///< seconds
    std::string image;             ///< colour image (PNG/JPEG), relative path; required
    std::string mask;              ///< traversability mask PNG (255 trav., 0 obstacle, 128 unknown)
    std::string depth;             ///< 16-bit depth PNG/PGM, units of DatasetInfo::depth_scale_m
    std::string truth;             ///< per-column ground truth CSV (see ColumnTruth)
    std::optional<Pose2> odom;     ///< wheel odometry, odometry frame
    std::optional<Pose2> gt_pose;  ///< true pose T_world_robot
    // Optional columns (RGB-D + infrared datasets; absent in older frames.csv files):
    std::string infrared;   ///< 16-bit active infrared PNG, registered to the depth image
    std::string material;   ///< 8-bit PNG: DatasetInfo::materials id per pixel, 0 = none
    std::string depth_fan;  ///< 16-bit depth PNG taken with the robot's fan blowing
};

/// One entry of a material image's legend (simulated datasets).
struct DatasetMaterial {
    int id = 0;                ///< the pixel value, 1..255
    std::string name;          ///< e.g. "tall_grass"
    bool traversable = false;  ///< the floor and vegetation are; walls, rocks, trunks are not
    bool moves = false;        ///< sways in an air stream (vegetation)
};

/// Ground truth per image column (one entry per column, index = column).
struct ColumnTruth {
    /// Image row of the first non-floor pixel going up from the bottom of the column; NaN when
    /// the column has no floor-to-obstacle transition (all floor, or nothing known).
    std::vector<float> boundary_row;
    /// Distance along the floor (metres) from the robot's origin to the obstacle's foot seen at
    /// the boundary; +inf when the floor reaches the horizon or beyond range_max; NaN unknown.
    std::vector<float> floor_range_m;
    /// Optional (the CSV's 4th column `thin`): 1 where the obstacle at the boundary is a thin
    /// leg (a cylinder of diameter <= 3 cm), else 0 (also where the column has no boundary).
    /// Empty when the file has no such column; otherwise one entry per column.
    std::vector<std::uint8_t> thin{};
};

struct DatasetInfo {
    std::string name;    ///< free text
    std::string source;  ///< e.g. "sim:lab seed 1", "tum-rgbd", "images"
    CameraModel camera;  ///< intrinsics, distortion, mounting
    /// When not empty, dataset.yaml takes the intrinsics from this OpenCV camera YAML (relative
    /// to the folder) instead of listing them; write_dataset then writes the reference and the
    /// mounting only, and does not touch the camera file.
    std::string camera_file;
    double range_min_m = 0.0;  ///< scans made from this dataset use these limits
    double range_max_m = 5.0;
    double depth_scale_m = 0.001;  ///< metres per depth-image unit
    std::string laser_log;         ///< CARMEN log beside the table, relative path, or ""
    /// Set for an omnidirectional camera: the mirror ring and panorama of its images
    /// (camera::OmniUnwarper); the ground truth's columns are the panorama's columns.
    std::optional<camera::OmniConfig> omni;
    /// The colour camera's field of view in the image's pixels (x, y, width, height) when it is
    /// smaller than the depth/IR one (Kinect v2); unset = the whole image.
    std::optional<std::array<int, 4>> colour_fov;
    std::vector<DatasetMaterial> materials;  ///< the legend of the `material` images
};

struct Dataset {
    std::filesystem::path root;  ///< the folder
    DatasetInfo info;
    std::vector<FrameRecord> frames;

    /// Absolute path of a path stored relative to the folder.
    std::filesystem::path resolve(const std::string& relative) const { return root / relative; }
};

/// Reads dataset.yaml and frames.csv from `dir`. Throws monoscan::Error naming the file and
/// line on a missing file, unknown key, bad number, wrong column count, etc. Every file the
/// table names (image, mask, depth, truth) and the laser log must exist; their contents are
/// read later (io/images.hpp, read_column_truth, read_carmen).
Dataset read_dataset(const std::filesystem::path& dir);
/// Writes dataset.yaml and frames.csv into dataset.root (atomically, each file). Throws
/// std::invalid_argument when the dataset breaks the format's rules (frame indices not 0..n-1,
/// an empty image path, a comma in a path, impossible camera or limits).
void write_dataset(const Dataset& dataset);

/// Reads a per-frame truth CSV with exactly `expected_columns` rows (column 0..W-1 in order),
/// with or without the optional `thin` column (the header says which).
ColumnTruth read_column_truth(const std::filesystem::path& csv, int expected_columns);
/// Writes the `thin` column when truth.thin is not empty (empty cells where boundary_row is
/// NaN). Throws std::invalid_argument when the vectors differ in length, a range is negative or
/// a thin flag is not 0 or 1.
void write_column_truth(const std::filesystem::path& csv, const ColumnTruth& truth);

/// The file name of frame i in a dataset's folders and in the pictures commands write:
/// "000012.png" for 12 and ".png".
std::string frame_file_name(int index, const std::string& extension);

/// Parses a frame range "A:B", "A:", ":B" or "" (all) into [first, last) clamped to
/// `frame_count`, like a Python slice (negative numbers count from the end). Throws
/// monoscan::Error on malformed text or an empty selection.
std::pair<int, int> parse_frame_range(const std::string& text, int frame_count);

}  // namespace monoscan::io
