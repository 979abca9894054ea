#include "io/camera_yaml.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {

constexpr std::array<MountKey, 6> kMountKeys{{
    {"mount_height_m", &CameraMounting::height_m, 1.0},
    {"mount_pitch_deg", &CameraMounting::pitch_rad, kDeg},
    {"mount_roll_deg", &CameraMounting::roll_rad, kDeg},
    {"mount_yaw_deg", &CameraMounting::yaw_rad, kDeg},
    {"mount_x_m", &CameraMounting::x_m, 1.0},
    {"mount_y_m", &CameraMounting::y_m, 1.0},
}};

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    return std::string(trim(text));
}

}  // namespace

const std::set<std::string>& calibration_extra_keys() {
    static const std::set<std::string> keys{"calibration_time",
                                            "nframes",
                                            "nr_of_frames",
                                            "board_width",
                                            "board_height",
                                            "square_size",
                                            "aspectRatio",
                                            "fix_aspect_ratio",
                                            "flags",
                                            "calibration_flags",
                                            "fisheye_model",
                                            "avg_reprojection_error",
                                            "per_view_reprojection_errors",
                                            "extrinsic_parameters",
                                            "image_points",
                                            "grid_points",
                                            "camera_name",
                                            "distortion_model",
                                            "rectification_matrix",
                                            "projection_matrix"};
    return keys;
}

std::span<const MountKey> mount_keys() { return kMountKeys; }

void set_intrinsics(CameraModel& camera, const std::vector<double>& K,
                    const std::vector<double>& distortion, const std::string& file, int line) {
    if (K.size() != 9)
        throw Error(file, line,
                    "camera_matrix: expected 9 numbers (3x3), got " + std::to_string(K.size()));
    if (std::abs(K[1]) > 1e-9 || K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0)
        throw Error(
            file, line,
            "camera_matrix: expected [fx 0 cx; 0 fy cy; 0 0 1] (zero skew, last row 0 0 1)");
    camera.fx = K[0];
    camera.cx = K[2];
    camera.fy = K[4];
    camera.cy = K[5];
    if (distortion.size() < 4 && !distortion.empty())
        throw Error(file, line, "distortion_coefficients: expected 4 or 5 terms (k1 k2 p1 p2 k3)");
    camera.distortion.fill(0.0);
    for (std::size_t i = 0; i < distortion.size(); ++i) {
        if (i < camera.distortion.size()) {
            camera.distortion[i] = distortion[i];
        } else if (distortion[i] != 0.0) {
            throw Error(file, line,
                        "distortion_coefficients: only OpenCV's 5-term model is supported; term " +
                            std::to_string(i + 1) + " is not zero");
        }
    }
}

void write_camera_yaml(const fs::path& path, const CameraModel& camera,
                       const CalibrationRecord& record) {
    camera.validate();
    if (record.avg_reprojection_error_px && !(*record.avg_reprojection_error_px >= 0.0))
        throw std::invalid_argument("avg_reprojection_error must be >= 0 pixels");
    write_atomic_with(path, [&](const fs::path& tmp) {
        try {
            // YAML whatever the name says: it is the one layout monoscan reads back.
            cv::FileStorage storage(tmp.string(),
                                    cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
            if (!storage.isOpened()) throw Error(path.string(), 0, "cannot write file");
            storage << "image_width" << camera.width;
            storage << "image_height" << camera.height;
            const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
            storage << "camera_matrix" << cv::Mat(K);
            cv::Mat D(5, 1, CV_64F);
            for (int i = 0; i < 5; ++i)
                D.at<double>(i) = camera.distortion[static_cast<std::size_t>(i)];
            storage << "distortion_coefficients" << D;
            for (const MountKey& m : kMountKeys)
                storage << m.name << camera.mounting.*m.field / m.to_field;
            // OpenCV's calibration sample's names for these keys.
            if (record.nr_of_frames) storage << "nr_of_frames" << *record.nr_of_frames;
            if (record.avg_reprojection_error_px)
                storage << "avg_reprojection_error" << *record.avg_reprojection_error_px;
            storage.release();
        } catch (const cv::Exception& e) {
            throw Error(path.string(), 0, "cannot write: " + one_line(e.err));
        }
    });
}

}  // namespace monoscan::io
