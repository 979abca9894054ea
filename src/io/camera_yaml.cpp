#include "io/camera_yaml.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>
#include <stdexcept>

#include <yaml-cpp/yaml.h>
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

// OpenCV reports parse errors as code StsParseError with func = "<file>(<line>): <message>".
Error storage_error(const std::string& file, const cv::Exception& e, const std::string& what) {
    if (e.code == cv::Error::StsParseError) {
        const std::size_t open = e.func.rfind('('), close = e.func.rfind("): ");
        if (open != std::string::npos && close != std::string::npos && open < close) {
            long long line = 0;
            try {
                line = parse_integer(e.func.substr(open + 1, close - open - 1), file, 0, "");
            } catch (const Error&) {
                line = 0;
            }
            return Error(file, static_cast<int>(line), what + e.func.substr(close + 3));
        }
    }
    return Error(file, 0, what + one_line(e.err));
}

// CameraModel::validate names fields; point at the key that sets them.
int line_for_field(const fs::path& path, const std::string& message) {
    for (const char* field : {"fx", "fy", "cx"})
        if (message.find(std::string(": ") + field) != std::string::npos)
            return find_yaml_key_line(path, "camera_matrix");
    if (message.find("distortion") != std::string::npos)
        return find_yaml_key_line(path, "distortion_coefficients");
    for (const MountKey& m : kMountKeys) {
        const std::string field = std::string(m.name).substr(6);  // "mount_height_m" -> height_m
        if (message.find(field.substr(0, field.rfind('_'))) != std::string::npos)
            return find_yaml_key_line(path, m.name);
    }
    return 0;
}

double node_number(const cv::FileNode& node, const std::string& file, int line,
                   const std::string& what) {
    if (!node.isReal() && !node.isInt()) throw Error(file, line, what + ": expected a number");
    const double value = static_cast<double>(node);
    if (std::isnan(value)) throw Error(file, line, what + ": NaN is not allowed");
    if (!std::isfinite(value)) throw Error(file, line, what + ": infinite value is not allowed");
    return value;
}

// The numbers of a matrix node: an OpenCV matrix or {rows, cols, data} mapping, or a list.
std::vector<double> node_values(const cv::FileNode& node, const std::string& file, int line,
                                const std::string& what) {
    std::vector<double> values;
    cv::FileNode list = node;
    if (node.isMap()) {
        list = node["data"];
        if (list.empty() || !list.isSeq())
            throw Error(file, line, what + ": matrix without a 'data' list");
        const cv::FileNode rows = node["rows"], cols = node["cols"];
        if (!rows.empty() && !cols.empty()) {
            const double n = node_number(rows, file, line, what + ".rows") *
                             node_number(cols, file, line, what + ".cols");
            if (n != static_cast<double>(list.size()))
                throw Error(file, line, what + ": rows x cols does not match the data length");
        }
    } else if (!node.isSeq()) {
        throw Error(file, line, what + ": expected a matrix or a list of numbers");
    }
    for (const cv::FileNode& item : list) values.push_back(node_number(item, file, line, what));
    return values;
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

int find_yaml_key_line(const fs::path& path, const std::string& key) {
    std::ifstream in(path);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.rfind(key, 0) != 0) continue;  // top-level keys start in column 0
        const std::string_view rest = trim(std::string_view(line).substr(key.size()));
        if (!rest.empty() && rest.front() == ':') return number;
    }
    return 0;
}

namespace {

// XML and JSON only: YAML files go to yaml-cpp (camera_yaml_read.cpp).
cv::FileStorage open_storage(const fs::path& path) {
    require_file(path);
    const std::string file = path.string();
    cv::FileStorage storage;
    try {
        storage.open(file, cv::FileStorage::READ);
    } catch (const cv::Exception& e) {
        throw storage_error(file, e, "cannot parse as an OpenCV XML/JSON file: ");
    } catch (const std::exception&) {
        // OpenCV's parser lets std::length_error out of some damaged files (found by fuzzing).
        throw Error(file, 0, "cannot parse as an OpenCV XML/JSON file");
    }
    if (!storage.isOpened()) throw Error(file, 0, "cannot open as an OpenCV file storage");
    return storage;
}

}  // namespace

CalibrationRecord read_calibration_record(const fs::path& path) {
    require_file(path);
    if (is_yaml_camera_file(path)) return read_yaml_camera_file(path).record;
    cv::FileStorage storage = open_storage(path);
    const std::string file = path.string();
    CalibrationRecord record;
    try {
        const cv::FileNode error = storage["avg_reprojection_error"];
        if (!error.empty()) {
            const int line = find_yaml_key_line(path, "avg_reprojection_error");
            const double v = node_number(error, file, line, "avg_reprojection_error");
            if (v < 0.0) throw Error(file, line, "avg_reprojection_error: must be >= 0 pixels");
            record.avg_reprojection_error_px = v;
        }
        const cv::FileNode frames = storage["nr_of_frames"];
        if (!frames.empty()) {
            const int line = find_yaml_key_line(path, "nr_of_frames");
            const double v = node_number(frames, file, line, "nr_of_frames");
            if (v != std::floor(v) || v < 0 || v > 1e9)
                throw Error(file, line, "nr_of_frames: expected a whole number >= 0");
            record.nr_of_frames = static_cast<int>(v);
        }
    } catch (const cv::Exception& e) {
        throw storage_error(file, e, "cannot read: ");
    }
    return record;
}

CameraModel read_camera_yaml(const fs::path& path) {
    require_file(path);
    if (is_yaml_camera_file(path)) return read_yaml_camera_file(path).camera;
    cv::FileStorage storage = open_storage(path);
    const std::string file = path.string();

    try {
        const cv::FileNode root = storage.root();
        if (!root.isMap()) throw Error(file, 0, "expected a mapping of keys at the top level");
        CameraModel camera;
        std::vector<double> K, D;
        bool have_width = false, have_height = false;
        for (const std::string& key : root.keys()) {
            const cv::FileNode node = root[key];
            const int line = find_yaml_key_line(path, key);
            if (key == "image_width" || key == "image_height") {
                const double v = node_number(node, file, line, key);
                if (v != std::floor(v) || v <= 0 || v > 1e6)
                    throw Error(file, line, key + ": expected a positive whole number of pixels");
                (key == "image_width" ? camera.width : camera.height) = static_cast<int>(v);
                (key == "image_width" ? have_width : have_height) = true;
            } else if (key == "camera_matrix") {
                K = node_values(node, file, line, key);
            } else if (key == "distortion_coefficients") {
                D = node_values(node, file, line, key);
            } else if (calibration_extra_keys().count(key) == 0) {
                bool known = false;
                for (const MountKey& m : kMountKeys) {
                    if (key != m.name) continue;
                    camera.mounting.*m.field = node_number(node, file, line, key) * m.to_field;
                    known = true;
                }
                if (!known) throw Error(file, line, "unknown key '" + key + "'");
            }
        }
        if (!have_width || !have_height)
            throw Error(file, 0, "missing image_width or image_height");
        if (K.empty()) throw Error(file, 0, "missing camera_matrix");
        set_intrinsics(camera, K, D, file, find_yaml_key_line(path, "camera_matrix"));
        try {
            camera.validate();
        } catch (const std::invalid_argument& e) {
            throw Error(file, line_for_field(path, e.what()), e.what());
        }
        return camera;
    } catch (const cv::Exception& e) {
        throw storage_error(file, e, "cannot read: ");
    }
}

void write_camera_yaml(const fs::path& path, const CameraModel& camera,
                       const CalibrationRecord& record) {
    camera.validate();
    if (record.avg_reprojection_error_px && !(*record.avg_reprojection_error_px >= 0.0))
        throw std::invalid_argument("avg_reprojection_error must be >= 0 pixels");
    write_atomic_with(path, [&](const fs::path& tmp) {
        try {
            cv::FileStorage storage(tmp.string(), cv::FileStorage::WRITE);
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
