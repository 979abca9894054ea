// Reading camera files, with yaml-cpp so that every error has its line: OpenCV's YAML layout
// (its "%YAML:1.0" line taken as a comment), the ROS camera_info layout (plain YAML, which
// cv::FileStorage refuses), hand-written files with the same keys, and OpenCV's JSON layout
// (JSON is YAML). No file reaches OpenCV's parsers: its YAML parser hangs and its XML parser
// crashes on some damaged files (found by fuzzing: fuzz/corpus/camera_yaml), so XML is refused.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "io/camera_yaml.hpp"
#include "io/text.hpp"
#include "io/yaml_util.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {

// A camera file is text: a control byte (besides tab, CR, LF) is refused with its line.
std::string read_camera_text(const fs::path& path) {
    require_file(path);
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    int line = 1;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte == '\n') ++line;
        if ((byte < 0x20 && byte != '\n' && byte != '\r' && byte != '\t') || byte == 0x7f)
            throw Error(
                path.string(), line,
                "not a text file (control byte " + std::to_string(static_cast<int>(byte)) + ")");
    }
    return text;
}

// The whole file as YAML. OpenCV's first line "%YAML:1.0" is not YAML 1.2 syntax: it becomes
// a comment.
YAML::Node load_camera_yaml(const fs::path& path) {
    std::string text = read_camera_text(path);
    const std::size_t start = text.find_first_not_of(" \t\r\n");
    if (start != std::string::npos && text[start] == '<')
        throw Error(path.string(),
                    1 + static_cast<int>(std::count(text.begin(), text.begin() + start, '\n')),
                    "an XML file: camera files are read as YAML (OpenCV's or ROS camera_info "
                    "layout) or OpenCV's JSON; save the calibration as .yml");
    if (start != std::string::npos && text.compare(start, 6, "%YAML:") == 0) text[start] = '#';
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw Error(path.string(), e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML: " + e.msg);
    }
}

// A matrix as OpenCV writes it (!!opencv-matrix {rows, cols, dt, data}; yaml-cpp keeps the tag
// apart), as ROS writes it ({rows, cols, data}), or a flat list.
std::vector<double> plain_values(const YAML::Node& node, const std::string& file,
                                 const std::string& what) {
    if (node.IsSequence()) return yaml_number_list(node, file, what);
    if (!node.IsMap())
        throw Error(file, yaml_line(node), what + ": expected a matrix or a list of numbers");
    for (const auto& kv : node) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
        // type_id: OpenCV's JSON layout ("opencv-matrix"), where YAML has the tag
        if (key != "rows" && key != "cols" && key != "data" && key != "dt" && key != "type_id")
            throw Error(file, yaml_line(kv.first), what + ": unknown key '" + key + "'");
    }
    if (!node["data"]) throw Error(file, yaml_line(node), what + ": matrix without a 'data' list");
    std::vector<double> values = yaml_number_list(node["data"], file, what + ".data");
    if (node["rows"] && node["cols"]) {
        const double rows = yaml_number(node["rows"], file, what + ".rows");
        const double cols = yaml_number(node["cols"], file, what + ".cols");
        if (rows * cols != static_cast<double>(values.size()))
            throw Error(file, yaml_line(node["data"]),
                        what + ": rows x cols (" + format_number(rows) + " x " +
                            format_number(cols) + ") does not match the " +
                            std::to_string(values.size()) + " numbers of data");
    }
    return values;
}

}  // namespace

CameraFile read_camera_yaml_file(const fs::path& path) {
    const std::string file = path.string();
    const YAML::Node root = load_camera_yaml(path);
    if (!root.IsMap())
        throw Error(file, yaml_line(root), "expected a mapping of keys at the top level");
    CameraFile out;
    CameraModel& camera = out.camera;
    std::vector<double> K, D;
    int k_line = 0, d_line = 0;
    bool have_width = false, have_height = false;
    std::set<std::string> seen;
    for (const auto& kv : root) {
        const int line = yaml_line(kv.first);
        if (!kv.first.IsScalar()) throw Error(file, line, "keys must be names");
        const std::string key = kv.first.Scalar();
        if (!seen.insert(key).second) throw Error(file, line, "duplicate key '" + key + "'");
        const YAML::Node& node = kv.second;
        if (key == "image_width" || key == "image_height") {
            const double v = yaml_number(node, file, key);
            if (v != std::floor(v) || v <= 0 || v > 1e6)
                throw Error(file, line, key + ": expected a positive whole number of pixels");
            (key == "image_width" ? camera.width : camera.height) = static_cast<int>(v);
            (key == "image_width" ? have_width : have_height) = true;
        } else if (key == "camera_matrix") {
            K = plain_values(node, file, key);
            k_line = line;
        } else if (key == "distortion_coefficients") {
            D = plain_values(node, file, key);
            d_line = line;
        } else if (key == "distortion_model") {
            const std::string model = yaml_string(node, file, key);
            // plumb_bob is OpenCV's 5-term model; rational_polynomial adds k4-k6, accepted when
            // they are zero (set_intrinsics checks). equidistant (fisheye) is another model.
            if (model != "plumb_bob" && model != "rational_polynomial")
                throw Error(file, line,
                            "distortion_model '" + model +
                                "' is not supported (plumb_bob or rational_polynomial)");
        } else if (key == "avg_reprojection_error") {
            const double v = yaml_number(node, file, key);
            if (v < 0.0) throw Error(file, line, key + ": must be >= 0 pixels");
            out.record.avg_reprojection_error_px = v;
        } else if (key == "nr_of_frames") {
            const double v = yaml_number(node, file, key);
            if (v != std::floor(v) || v < 0 || v > 1e9)
                throw Error(file, line, key + ": expected a whole number >= 0");
            out.record.nr_of_frames = static_cast<int>(v);
        } else if (calibration_extra_keys().count(key) == 0) {
            bool known = false;
            for (const MountKey& m : mount_keys()) {
                if (key != m.name) continue;
                camera.mounting.*m.field = yaml_number(node, file, key) * m.to_field;
                known = true;
            }
            if (!known) throw Error(file, line, "unknown key '" + key + "'");
        }
    }
    if (!have_width || !have_height) throw Error(file, 0, "missing image_width or image_height");
    if (K.empty()) throw Error(file, 0, "missing camera_matrix");
    // set_intrinsics' distortion checks, here so that they name distortion_coefficients' line.
    if (!D.empty() && D.size() < 4)
        throw Error(file, d_line,
                    "distortion_coefficients: expected 4 or 5 terms (k1 k2 p1 p2 k3)");
    for (std::size_t i = 5; i < D.size(); ++i)
        if (D[i] != 0.0)
            throw Error(file, d_line,
                        "distortion_coefficients: only OpenCV's 5-term model is supported; term " +
                            std::to_string(i + 1) + " is not zero");
    set_intrinsics(camera, K, D, file, k_line);
    try {
        camera.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(file, k_line, e.what());
    }
    return out;
}

CameraModel read_camera_yaml(const fs::path& path) { return read_camera_yaml_file(path).camera; }

CalibrationRecord read_calibration_record(const fs::path& path) {
    return read_camera_yaml_file(path).record;
}

}  // namespace monoscan::io
