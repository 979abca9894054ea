#pragma once
// Camera intrinsics in OpenCV's layout (camera_matrix, distortion_coefficients, image_width,
// image_height), written as OpenCV's YAML through cv::FileStorage and read with yaml-cpp
// (camera_yaml_read.cpp): OpenCV's YAML ("%YAML:1.0") and JSON layouts and plain YAML (ROS
// camera_info); XML is refused. Plus monoscan's optional mounting keys (mount_height_m,
// mount_pitch_deg, mount_roll_deg, mount_yaw_deg, mount_x_m, mount_y_m). Other keys OpenCV's
// calibration sample writes (calibration_time, nr_of_frames, avg_reprojection_error, ...) are
// accepted and ignored; any other key is an error.
//
// camera_matrix may be an OpenCV matrix (!!opencv-matrix with rows, cols, dt, data), a plain
// mapping with rows, cols and data (ROS camera_info files) or a flat list of 9 numbers,
// row-major, with zero skew and last row 0 0 1. distortion_coefficients holds 4 or 5 terms
// (k1 k2 p1 p2 [k3]); more are accepted only when the extra terms are zero, since CameraModel
// models OpenCV's 5-term distortion. Missing mounting keys keep CameraMounting's defaults.

#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "core/camera_model.hpp"

namespace monoscan::io {

/// Throws monoscan::Error naming the file (and the key's line) on a missing file, a parse error,
/// a missing or unknown key, a non-finite number or an impossible value (CameraModel::validate).
CameraModel read_camera_yaml(const std::filesystem::path& path);
/// What a calibration says about itself, kept beside the intrinsics under the keys OpenCV's
/// calibration sample uses (avg_reprojection_error, nr_of_frames): `calibrate` writes it, and
/// the commands that rewrite a camera file (mount, fit-range) carry it over.
struct CalibrationRecord {
    std::optional<double> avg_reprojection_error_px;  ///< RMS over all corners, pixels
    std::optional<int> nr_of_frames;                  ///< views the calibration used
};
/// The record's keys of a camera file; absent keys stay empty. Throws monoscan::Error naming
/// the file and line as read_camera_yaml does (unreadable file, a key that is not a number >= 0).
CalibrationRecord read_calibration_record(const std::filesystem::path& path);

/// Writes OpenCV's YAML layout atomically, whatever the extension. The record's keys are written
/// when set (std::invalid_argument for a negative error).
void write_camera_yaml(const std::filesystem::path& path, const CameraModel& camera,
                       const CalibrationRecord& record = {});

/// What read_camera_yaml and read_calibration_record read, in one pass: ROS camera_info's keys
/// too (camera_name, distortion_model plumb_bob or rational_polynomial, rectification_matrix,
/// projection_matrix; all but distortion_model ignored). A repeated key is an error.
struct CameraFile {
    CameraModel camera;
    CalibrationRecord record;
};
CameraFile read_camera_yaml_file(const std::filesystem::path& path);

/// One mounting key, shared by camera YAML files and dataset.yaml: the key, the field it sets
/// and the factor from the file's unit (degrees or metres) to the field's (radians, metres).
struct MountKey {
    const char* name;
    double CameraMounting::*field;
    double to_field;
};
std::span<const MountKey> mount_keys();

/// Keys OpenCV's calibration sample and ROS camera_info files write that carry nothing monoscan
/// models (how the calibration was made; a mono camera's rectification, the identity, and its
/// projection, the camera matrix): both readers accept and ignore them, so those files load.
/// Keys a reader does use (the ROS reader's distortion_model) are matched before this list.
const std::set<std::string>& calibration_extra_keys();

/// Sets the intrinsics from a row-major 3x3 camera matrix and OpenCV distortion terms, with the
/// checks described above. Throws monoscan::Error(file, line, ...) when they do not fit.
void set_intrinsics(CameraModel& camera, const std::vector<double>& camera_matrix,
                    const std::vector<double>& distortion, const std::string& file, int line);

}  // namespace monoscan::io
