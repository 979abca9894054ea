#include "io/dataset.hpp"

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/camera_yaml.hpp"
#include "io/text.hpp"
#include "io/yaml_util.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {

// A name the system refuses (too long) is not a file there: false, not a filesystem_error.
bool is_regular_file_noexcept(const fs::path& path) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

constexpr const char* kDatasetFormat = "monoscan-dataset";
constexpr int kVersion = 1;
constexpr const char* kFramesHeader =
    "index,stamp,image,mask,depth,truth,odom_x,odom_y,odom_theta,gt_x,gt_y,gt_theta";
constexpr std::size_t kFrameColumns = 12;
// The optional RGB-D + infrared columns, written only when some frame has one of them.
constexpr const char* kFramesHeaderRgbdIr =
    "index,stamp,image,mask,depth,truth,odom_x,odom_y,odom_theta,gt_x,gt_y,gt_theta,infrared,"
    "material,depth_fan";
constexpr std::size_t kFrameColumnsRgbdIr = 15;
constexpr const char* kTruthHeader = "column,boundary_row,floor_range_m";
constexpr const char* kTruthHeaderThin = "column,boundary_row,floor_range_m,thin";

// ---- dataset.yaml -----------------------------------------------------------------------

std::vector<double> yaml_numbers(const YAML::Node& node, const std::string& file,
                                 const std::string& what) {
    YAML::Node list = node;
    if (node.IsMap()) {  // OpenCV's {rows, cols, dt, data} layout
        for (const auto& item : node) {
            const std::string key = item.first.Scalar();
            if (key != "rows" && key != "cols" && key != "dt" && key != "data")
                throw Error(file, yaml_line(item.first),
                            what + ": unknown key '" + key + "' in matrix");
        }
        list = node["data"];
    }
    if (!list) throw Error(file, yaml_line(node), what + ": matrix without a 'data' list");
    return yaml_number_list(list, file, what);
}

CameraModel parse_camera(const YAML::Node& node, const fs::path& root, const std::string& file,
                         std::string& camera_file) {
    if (!node.IsMap()) throw Error(file, yaml_line(node), "camera: expected a mapping");
    CameraModel camera;
    std::vector<double> K, D;
    bool have_width = false, have_height = false;
    int mount_line[6] = {};
    CameraMounting mounting_from_keys;
    for (const auto& item : node) {
        const std::string key = item.first.Scalar();
        const int line = yaml_line(item.first);
        if (key == "image_width" || key == "image_height") {
            const double v = yaml_number(item.second, file, "camera." + key);
            if (v != std::floor(v) || v <= 0 || v > 1e6)
                throw Error(file, line, "camera." + key + ": expected a positive whole number");
            (key == "image_width" ? camera.width : camera.height) = static_cast<int>(v);
            (key == "image_width" ? have_width : have_height) = true;
        } else if (key == "camera_matrix") {
            K = yaml_numbers(item.second, file, "camera.camera_matrix");
        } else if (key == "distortion_coefficients") {
            D = yaml_numbers(item.second, file, "camera.distortion_coefficients");
        } else if (key == "camera_file") {
            camera_file = yaml_string(item.second, file, "camera.camera_file");
            if (camera_file.empty()) throw Error(file, line, "camera.camera_file: empty path");
        } else {
            std::size_t i = 0;
            for (; i < mount_keys().size(); ++i)
                if (key == mount_keys()[i].name) break;
            if (i == mount_keys().size())
                throw Error(file, line, "camera: unknown key '" + key + "'");
            const MountKey& m = mount_keys()[i];
            mounting_from_keys.*m.field =
                yaml_number(item.second, file, "camera." + key) * m.to_field;
            mount_line[i] = line;
        }
    }
    const int camera_line = yaml_line(node);
    if (!camera_file.empty()) {
        if (have_width || have_height || !K.empty() || !D.empty())
            throw Error(file, camera_line,
                        "camera: give either camera_file or the intrinsics, not both");
        camera = read_camera_yaml(root / camera_file);
    } else {
        if (!have_width || !have_height)
            throw Error(file, camera_line, "camera: missing image_width or image_height");
        if (K.empty()) throw Error(file, camera_line, "camera: missing camera_matrix");
        set_intrinsics(camera, K, D, file, camera_line);
    }
    // Mounting keys in dataset.yaml override those of a camera file.
    for (std::size_t i = 0; i < mount_keys().size(); ++i)
        if (mount_line[i] > 0)
            camera.mounting.*mount_keys()[i].field = mounting_from_keys.*mount_keys()[i].field;
    try {
        camera.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(file, camera_line, e.what());
    }
    return camera;
}

camera::OmniConfig parse_omni(const YAML::Node& node, const std::string& file) {
    const int line = yaml_line(node);
    if (!node.IsMap()) throw Error(file, line, "omni: expected a mapping");
    camera::OmniConfig omni;
    for (const auto& item : node) {
        const std::string key = item.first.Scalar();
        const int key_line = yaml_line(item.first);
        if (key == "centre_u_px") {
            omni.centre_u_px = yaml_number(item.second, file, key);
        } else if (key == "centre_v_px") {
            omni.centre_v_px = yaml_number(item.second, file, key);
        } else if (key == "inner_radius_px") {
            omni.inner_radius_px = yaml_number(item.second, file, key);
        } else if (key == "outer_radius_px") {
            omni.outer_radius_px = yaml_number(item.second, file, key);
        } else if (key == "columns") {
            omni.columns = static_cast<int>(yaml_number(item.second, file, key));
        } else if (key == "rows") {
            omni.rows = static_cast<int>(yaml_number(item.second, file, key));
        } else {
            throw Error(file, key_line, "omni: unknown key '" + key + "'");
        }
    }
    try {
        omni.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(file, line, e.what());
    }
    return omni;
}

std::vector<DatasetMaterial> parse_materials(const YAML::Node& node, const std::string& file) {
    if (!node.IsSequence())
        throw Error(file, yaml_line(node), "materials: expected a list of {id, name, ...}");
    std::vector<DatasetMaterial> list;
    for (const YAML::Node& item : node) {
        const int line = yaml_line(item);
        if (!item.IsMap() || !item["id"] || !item["name"])
            throw Error(file, line, "materials: each entry needs id and name");
        DatasetMaterial m;
        const double id = yaml_number(item["id"], file, "materials.id");
        if (!(id >= 1 && id <= 255) || id != static_cast<int>(id))
            throw Error(file, line, "materials.id: must be an integer in 1..255");
        m.id = static_cast<int>(id);
        m.name = yaml_string(item["name"], file, "materials.name");
        try {
            m.traversable = item["traversable"] && item["traversable"].as<bool>();
            m.moves = item["moves"] && item["moves"].as<bool>();
        } catch (const YAML::Exception&) {
            throw Error(file, line, "materials: traversable and moves must be true or false");
        }
        list.push_back(m);
    }
    return list;
}

DatasetInfo parse_dataset_yaml(const fs::path& path, const fs::path& root) {
    const std::string file = path.string();
    const YAML::Node doc = load_yaml_file(file);
    if (!doc.IsMap()) throw Error(file, 0, "expected a mapping of keys (is this a dataset.yaml?)");

    DatasetInfo info;
    bool have_format = false, have_version = false, have_camera = false;
    int range_line = 0;
    for (const auto& item : doc) {
        const std::string key = item.first.Scalar();
        const int line = yaml_line(item.first);
        const YAML::Node& value = item.second;
        if (key == "format") {
            if (yaml_string(value, file, key) != kDatasetFormat)
                throw Error(file, line,
                            std::string("format: expected '") + kDatasetFormat + "', got '" +
                                yaml_string(value, file, key) + "'");
            have_format = true;
        } else if (key == "version") {
            const double v = yaml_number(value, file, key);
            if (v != kVersion)
                throw Error(file, line,
                            "version: unsupported version " + format_number(v) + " (this is 1)");
            have_version = true;
        } else if (key == "name") {
            info.name = yaml_string(value, file, key);
        } else if (key == "source") {
            info.source = yaml_string(value, file, key);
        } else if (key == "camera") {
            info.camera = parse_camera(value, root, file, info.camera_file);
            have_camera = true;
        } else if (key == "range_min_m") {
            info.range_min_m = yaml_number(value, file, key);
            range_line = line;
        } else if (key == "range_max_m") {
            info.range_max_m = yaml_number(value, file, key);
            range_line = line;
        } else if (key == "depth_scale_m") {
            info.depth_scale_m = yaml_number(value, file, key);
            if (info.depth_scale_m <= 0)
                throw Error(file, line, "depth_scale_m: must be positive (metres per unit)");
        } else if (key == "laser_log") {
            info.laser_log = yaml_string(value, file, key);
            if (!info.laser_log.empty() && !is_regular_file_noexcept(root / info.laser_log))
                throw Error(file, line, "laser_log: file not found: " + info.laser_log);
        } else if (key == "omni") {
            info.omni = parse_omni(value, file);
        } else if (key == "colour_fov") {
            const std::vector<double> r = yaml_numbers(value, file, key);
            if (r.size() != 4)
                throw Error(file, line, "colour_fov: expected [x, y, width, height]");
            std::array<int, 4> fov{};
            for (std::size_t k = 0; k < 4; ++k) fov[k] = static_cast<int>(r[k]);
            if (fov[0] < 0 || fov[1] < 0 || fov[2] < 1 || fov[3] < 1)
                throw Error(file, line, "colour_fov: expected [x, y, width, height], sizes >= 1");
            info.colour_fov = fov;
        } else if (key == "materials") {
            info.materials = parse_materials(value, file);
        } else {
            throw Error(file, line, "unknown key '" + key + "'");
        }
    }
    if (!have_format) throw Error(file, 0, std::string("missing 'format: ") + kDatasetFormat + "'");
    if (!have_version) throw Error(file, 0, "missing 'version: 1'");
    if (!have_camera) throw Error(file, 0, "missing 'camera'");
    if (info.range_min_m < 0 || info.range_max_m <= info.range_min_m)
        throw Error(file, range_line,
                    "range_min_m/range_max_m: need 0 <= range_min_m < range_max_m");
    return info;
}

void emit_number(YAML::Emitter& out, const char* key, double value) {
    out << YAML::Key << key << YAML::Value << format_number(value);
}

std::string dataset_yaml_text(const DatasetInfo& info) {
    YAML::Emitter out;
    out << YAML::BeginMap;
    out << YAML::Key << "format" << YAML::Value << kDatasetFormat;
    out << YAML::Key << "version" << YAML::Value << kVersion;
    out << YAML::Key << "name" << YAML::Value << info.name;
    out << YAML::Key << "source" << YAML::Value << info.source;
    out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
    const CameraModel& c = info.camera;
    if (!info.camera_file.empty()) {
        out << YAML::Key << "camera_file" << YAML::Value << info.camera_file;
    } else {
        out << YAML::Key << "image_width" << YAML::Value << c.width;
        out << YAML::Key << "image_height" << YAML::Value << c.height;
        out << YAML::Key << "camera_matrix" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (double v : {c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0}) out << format_number(v);
        out << YAML::EndSeq;
        out << YAML::Key << "distortion_coefficients" << YAML::Value << YAML::Flow
            << YAML::BeginSeq;
        for (double v : c.distortion) out << format_number(v);
        out << YAML::EndSeq;
    }
    for (const MountKey& m : mount_keys())
        emit_number(out, m.name, c.mounting.*m.field / m.to_field);
    out << YAML::EndMap;
    emit_number(out, "range_min_m", info.range_min_m);
    emit_number(out, "range_max_m", info.range_max_m);
    emit_number(out, "depth_scale_m", info.depth_scale_m);
    out << YAML::Key << "laser_log" << YAML::Value << info.laser_log;
    if (info.omni) {
        out << YAML::Key << "omni" << YAML::Value << YAML::BeginMap;
        emit_number(out, "centre_u_px", info.omni->centre_u_px);
        emit_number(out, "centre_v_px", info.omni->centre_v_px);
        emit_number(out, "inner_radius_px", info.omni->inner_radius_px);
        emit_number(out, "outer_radius_px", info.omni->outer_radius_px);
        out << YAML::Key << "columns" << YAML::Value << info.omni->columns;
        out << YAML::Key << "rows" << YAML::Value << info.omni->rows;
        out << YAML::EndMap;
    }
    if (info.colour_fov) {
        out << YAML::Key << "colour_fov" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (int v : *info.colour_fov) out << v;
        out << YAML::EndSeq;
    }
    if (!info.materials.empty()) {
        out << YAML::Key << "materials" << YAML::Value << YAML::BeginSeq;
        for (const DatasetMaterial& m : info.materials)
            out << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << m.id
                << YAML::Key << "name" << YAML::Value << m.name << YAML::Key << "traversable"
                << YAML::Value << m.traversable << YAML::Key << "moves" << YAML::Value << m.moves
                << YAML::EndMap;
        out << YAML::EndSeq;
    }
    out << YAML::EndMap;
    return std::string(out.c_str()) + "\n";
}

// ---- frames.csv ---------------------------------------------------------------------------

std::optional<Pose2> parse_pose(const std::vector<std::string_view>& fields, std::size_t first,
                                const std::string& file, int line, const char* prefix) {
    const std::string p = prefix;
    const bool any =
        !fields[first].empty() || !fields[first + 1].empty() || !fields[first + 2].empty();
    if (!any) return std::nullopt;
    if (fields[first].empty() || fields[first + 1].empty() || fields[first + 2].empty())
        throw Error(file, line, p + "_x, " + p + "_y, " + p + "_theta: give all three or none");
    return Pose2(parse_coordinate(fields[first], file, line, p + "_x"),
                 parse_coordinate(fields[first + 1], file, line, p + "_y"),
                 parse_finite(fields[first + 2], file, line, p + "_theta"));
}

void check_listed_file(const fs::path& root, const std::string& relative, const std::string& file,
                       int line, const char* column) {
    if (relative.empty()) return;
    if (!is_regular_file_noexcept(root / relative))
        throw Error(file, line, std::string(column) + ": file not found: " + relative);
}

std::vector<FrameRecord> parse_frames_csv(const fs::path& path, const fs::path& root) {
    LineReader reader(path);
    const std::string& file = reader.file();
    std::string line;
    if (!reader.next(line) || (trim(line) != kFramesHeader && trim(line) != kFramesHeaderRgbdIr))
        throw Error(file, 1, std::string("expected the header line '") + kFramesHeader + "'");
    const bool rgbd_ir = trim(line) == kFramesHeaderRgbdIr;
    const std::size_t n_columns = rgbd_ir ? kFrameColumnsRgbdIr : kFrameColumns;
    std::vector<FrameRecord> frames;
    while (reader.next(line)) {
        const int n = reader.line_number();
        if (trim(line).empty()) continue;
        std::vector<std::string_view> fields = split(line, ',');
        if (fields.size() != n_columns)
            throw Error(file, n,
                        "expected " + std::to_string(n_columns) + " columns, got " +
                            std::to_string(fields.size()) + " (truncated line?)");
        for (auto& f : fields) f = trim(f);
        FrameRecord frame;
        const long long index = parse_integer(fields[0], file, n, "index");
        const auto expected = static_cast<long long>(frames.size());
        if (index < expected && index >= 0)
            throw Error(file, n, "duplicate index " + std::to_string(index));
        if (index != expected)
            throw Error(file, n,
                        "index " + std::to_string(index) + " out of order, expected " +
                            std::to_string(expected) + " (indices count 0, 1, 2, ...)");
        frame.index = static_cast<int>(index);
        frame.stamp = parse_finite(fields[1], file, n, "stamp");
        frame.image = std::string(fields[2]);
        if (frame.image.empty()) throw Error(file, n, "image: missing (the image is required)");
        frame.mask = std::string(fields[3]);
        frame.depth = std::string(fields[4]);
        frame.truth = std::string(fields[5]);
        frame.odom = parse_pose(fields, 6, file, n, "odom");
        frame.gt_pose = parse_pose(fields, 9, file, n, "gt");
        check_listed_file(root, frame.image, file, n, "image");
        check_listed_file(root, frame.mask, file, n, "mask");
        check_listed_file(root, frame.depth, file, n, "depth");
        check_listed_file(root, frame.truth, file, n, "truth");
        if (rgbd_ir) {
            frame.infrared = std::string(fields[12]);
            frame.material = std::string(fields[13]);
            frame.depth_fan = std::string(fields[14]);
            check_listed_file(root, frame.infrared, file, n, "infrared");
            check_listed_file(root, frame.material, file, n, "material");
            check_listed_file(root, frame.depth_fan, file, n, "depth_fan");
        }
        frames.push_back(std::move(frame));
    }
    if (frames.empty()) throw Error(file, 0, "no frames");
    return frames;
}

void check_path_cell(const std::string& value, int index, const char* column) {
    if (value.find_first_of(",\n\r") != std::string::npos)
        throw std::invalid_argument("write_dataset: frame " + std::to_string(index) + " " + column +
                                    " path contains a comma or line break");
}

std::string frames_csv_text(const std::vector<FrameRecord>& frames) {
    std::ostringstream out;
    bool rgbd_ir = false;
    for (const FrameRecord& f : frames)
        rgbd_ir = rgbd_ir || !f.infrared.empty() || !f.material.empty() || !f.depth_fan.empty();
    out << (rgbd_ir ? kFramesHeaderRgbdIr : kFramesHeader) << '\n';
    const auto pose_cells = [&](const std::optional<Pose2>& pose) {
        if (!pose) return std::string(",,");
        return format_number(pose->x) + "," + format_number(pose->y) + "," +
               format_number(pose->theta);
    };
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const FrameRecord& f = frames[i];
        if (f.index != static_cast<int>(i))
            throw std::invalid_argument("write_dataset: frame " + std::to_string(i) +
                                        " has index " + std::to_string(f.index));
        if (f.image.empty())
            throw std::invalid_argument("write_dataset: frame " + std::to_string(i) +
                                        " has no image");
        if (!std::isfinite(f.stamp))
            throw std::invalid_argument("write_dataset: frame " + std::to_string(i) +
                                        " has a non-finite stamp");
        check_path_cell(f.image, f.index, "image");
        check_path_cell(f.mask, f.index, "mask");
        check_path_cell(f.depth, f.index, "depth");
        check_path_cell(f.truth, f.index, "truth");
        check_path_cell(f.infrared, f.index, "infrared");
        check_path_cell(f.material, f.index, "material");
        check_path_cell(f.depth_fan, f.index, "depth_fan");
        out << f.index << ',' << format_number(f.stamp) << ',' << f.image << ',' << f.mask << ','
            << f.depth << ',' << f.truth << ',' << pose_cells(f.odom) << ','
            << pose_cells(f.gt_pose);
        if (rgbd_ir) out << ',' << f.infrared << ',' << f.material << ',' << f.depth_fan;
        out << '\n';
    }
    return out.str();
}

}  // namespace

Dataset read_dataset(const fs::path& dir) {
    std::error_code ec;  // a name the system refuses (too long) is not found, not a crash
    if (!fs::is_directory(dir, ec)) throw Error(dir.string(), 0, "dataset folder not found");
    Dataset dataset;
    dataset.root = dir;
    dataset.info = parse_dataset_yaml(dir / "dataset.yaml", dir);
    dataset.frames = parse_frames_csv(dir / "frames.csv", dir);
    return dataset;
}

void write_dataset(const Dataset& dataset) {
    const DatasetInfo& info = dataset.info;
    try {
        info.camera.validate();
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("write_dataset: ") + e.what());
    }
    if (!(info.range_min_m >= 0 && info.range_max_m > info.range_min_m &&
          std::isfinite(info.range_max_m)))
        throw std::invalid_argument("write_dataset: need 0 <= range_min_m < range_max_m");
    if (!(info.depth_scale_m > 0 && std::isfinite(info.depth_scale_m)))
        throw std::invalid_argument("write_dataset: depth_scale_m must be positive");
    const std::string csv = frames_csv_text(dataset.frames);
    write_file_atomic(dataset.root / "dataset.yaml", dataset_yaml_text(info));
    write_file_atomic(dataset.root / "frames.csv", csv);
}

ColumnTruth read_column_truth(const fs::path& csv, int expected_columns) {
    LineReader reader(csv);
    const std::string& file = reader.file();
    std::string line;
    if (!reader.next(line) || (trim(line) != kTruthHeader && trim(line) != kTruthHeaderThin))
        throw Error(file, 1,
                    std::string("expected the header line '") + kTruthHeader + "' or '" +
                        kTruthHeaderThin + "'");
    // The 4th column `thin` is optional (files written before it have 3).
    const bool with_thin = trim(line) == kTruthHeaderThin;
    const std::size_t n_fields = with_thin ? 4 : 3;
    ColumnTruth truth;
    const auto unknown = [](std::string_view cell) {
        return cell.empty() || cell == "nan" || cell == "NaN";
    };
    while (reader.next(line)) {
        const int n = reader.line_number();
        if (trim(line).empty()) continue;
        std::vector<std::string_view> fields = split(line, ',');
        if (fields.size() != n_fields)
            throw Error(file, n,
                        "expected " + std::to_string(n_fields) + " columns, got " +
                            std::to_string(fields.size()) + " (truncated line?)");
        for (auto& f : fields) f = trim(f);
        const long long column = parse_integer(fields[0], file, n, "column");
        const auto expected = static_cast<long long>(truth.boundary_row.size());
        if (column != expected)
            throw Error(file, n,
                        "column " + std::to_string(column) + " out of order, expected " +
                            std::to_string(expected));
        if (column >= expected_columns)
            throw Error(
                file, n,
                "more rows than the image's " + std::to_string(expected_columns) + " columns");
        const float row =
            unknown(fields[1])
                ? NAN
                : static_cast<float>(parse_finite(fields[1], file, n, "boundary_row"));
        float range = NAN;
        if (fields[2] == "inf" || fields[2] == "+inf") {
            range = INFINITY;
        } else if (!unknown(fields[2])) {
            range = static_cast<float>(parse_finite(fields[2], file, n, "floor_range_m"));
            if (range < 0) throw Error(file, n, "floor_range_m: negative range");
        }
        truth.boundary_row.push_back(row);
        truth.floor_range_m.push_back(range);
        if (with_thin) {
            // Empty where the column has no boundary: not a thin leg.
            if (fields[3] != "" && fields[3] != "0" && fields[3] != "1")
                throw Error(file, n,
                            "thin: expected 0, 1 or empty, got '" + std::string(fields[3]) + "'");
            truth.thin.push_back(fields[3] == "1" ? 1 : 0);
        }
    }
    if (static_cast<int>(truth.boundary_row.size()) != expected_columns)
        throw Error(file, reader.line_number(),
                    "has " + std::to_string(truth.boundary_row.size()) +
                        " rows, expected one per image column (" +
                        std::to_string(expected_columns) + ")");
    return truth;
}

void write_column_truth(const fs::path& csv, const ColumnTruth& truth) {
    if (truth.boundary_row.size() != truth.floor_range_m.size())
        throw std::invalid_argument(
            "write_column_truth: boundary_row and floor_range_m differ in "
            "length");
    const bool with_thin = !truth.thin.empty();
    if (with_thin && truth.thin.size() != truth.boundary_row.size())
        throw std::invalid_argument("write_column_truth: thin and boundary_row differ in length");
    std::ostringstream out;
    out << (with_thin ? kTruthHeaderThin : kTruthHeader) << '\n';
    for (std::size_t i = 0; i < truth.boundary_row.size(); ++i) {
        const float range = truth.floor_range_m[i];
        if (range < 0 || range == -INFINITY)
            throw std::invalid_argument("write_column_truth: negative floor_range_m at column " +
                                        std::to_string(i));
        out << i << ',' << format_number(truth.boundary_row[i]) << ',' << format_number(range);
        if (with_thin) {
            if (truth.thin[i] > 1)
                throw std::invalid_argument("write_column_truth: thin must be 0 or 1 at column " +
                                            std::to_string(i));
            out << ',';
            if (!std::isnan(truth.boundary_row[i])) out << static_cast<int>(truth.thin[i]);
        }
        out << '\n';
    }
    write_file_atomic(csv, out.str());
}

std::pair<int, int> parse_frame_range(const std::string& text, int frame_count) {
    const std::string_view t = trim(text);
    const auto fail = [&](const std::string& why) -> Error {
        return Error("--frames", 0, "'" + text + "': " + why);
    };
    int first = 0, last = frame_count;
    if (!t.empty()) {
        const std::size_t colon = t.find(':');
        if (colon == std::string_view::npos || t.find(':', colon + 1) != std::string_view::npos)
            throw fail("expected A:B, A: or :B (0-based, B excluded)");
        const auto bound = [&](std::string_view part, int fallback) {
            part = trim(part);
            if (part.empty()) return fallback;
            long long v = 0;
            try {
                v = parse_integer(part, "--frames", 0, "frame number");
            } catch (const Error&) {
                throw fail("'" + std::string(part) + "' is not a whole number");
            }
            if (v < 0) v += frame_count;  // like a Python slice
            return static_cast<int>(std::clamp<long long>(v, 0, frame_count));
        };
        first = bound(t.substr(0, colon), 0);
        last = bound(t.substr(colon + 1), frame_count);
    }
    if (first >= last)
        throw fail("selects no frames (the dataset has " + std::to_string(frame_count) + ")");
    return {first, last};
}

std::string frame_file_name(int index, const std::string& extension) {
    std::ostringstream s;
    s << std::setw(6) << std::setfill('0') << index << extension;
    return s.str();
}

}  // namespace monoscan::io
