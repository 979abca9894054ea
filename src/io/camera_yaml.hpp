#pragma once
// Camera intrinsics in OpenCV's YAML layout (camera_matrix, distortion_coefficients,
// image_width, image_height), read and written through cv::FileStorage, plus monoscan's
// optional mounting keys (mount_height_m, mount_pitch_deg, mount_roll_deg, mount_yaw_deg,
// mount_x_m, mount_y_m). Other keys OpenCV's calibration sample writes (calibration_time,
// nr_of_frames, avg_reprojection_error, ...) are accepted and ignored; any other key is an error.

#include <filesystem>

#include "core/camera_model.hpp"

namespace monoscan::io {

CameraModel read_camera_yaml(const std::filesystem::path& path);
void write_camera_yaml(const std::filesystem::path& path, const CameraModel& camera);

}  // namespace monoscan::io
