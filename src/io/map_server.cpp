#include "io/map_server.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include <opencv2/core.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/images.hpp"
#include "io/text.hpp"
#include "io/yaml_util.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {

constexpr std::uint8_t kSavedFree = 254, kSavedOccupied = 0, kSavedUnknown = 205;

void check_thresholds(double free_thresh, double occupied_thresh, const std::string& file,
                      int line) {
    if (!(free_thresh >= 0 && free_thresh < occupied_thresh && occupied_thresh <= 1))
        throw Error(file, line,
                    "free_thresh/occupied_thresh: need 0 <= free_thresh < occupied_thresh <= 1");
}

// ROS map_server image_loader: one pixel (channel mean `c`, `alpha` 0..255) -> cell value.
std::int8_t cell_from_pixel(double c, double alpha, const MapServerMap& m) {
    if (m.negate) c = 255.0 - c;
    if (m.mode == "raw") return static_cast<std::int8_t>(static_cast<int>(c));
    const double occ = (255.0 - c) / 255.0;
    if (occ > m.occupied_thresh) return 100;
    if (occ < m.free_thresh) return 0;
    if (m.mode == "trinary" || alpha < 1.0) return -1;  // fully transparent: unknown
    const double ratio = (occ - m.free_thresh) / (m.occupied_thresh - m.free_thresh);
    return static_cast<std::int8_t>(99 * ratio);  // truncated, as map_server's int assignment
}

// Binary PGM (P5, 8-bit), parsed here so that a truncated file gets a precise message; other
// formats go through OpenCV.
std::optional<cv::Mat> read_p5(const fs::path& path) {
    require_file(path);
    std::ifstream in(path, std::ios::binary);
    char magic[2] = {};
    if (!in.read(magic, 2) || magic[0] != 'P' || magic[1] != '5') return std::nullopt;
    const std::string file = path.string();
    long long header[3] = {};  // width, height, maxval
    for (long long& value : header) {
        in >> std::ws;
        while (in.peek() == '#') {  // comment lines between header fields
            std::string comment;
            std::getline(in, comment);
            in >> std::ws;
        }
        if (!(in >> value)) throw Error(file, 0, "PGM: truncated or malformed header");
    }
    if (header[0] <= 0 || header[1] <= 0 || header[0] > 100000 || header[1] > 100000)
        throw Error(file, 0, "PGM: impossible size");
    // The memory limit of a map (as mapping::MappingConfig::max_cells, with room for maps made
    // by other tools): 1e8 cells.
    if (header[0] * header[1] > 100000000LL)
        throw Error(file, 0,
                    "PGM: " + std::to_string(header[0]) + " x " + std::to_string(header[1]) +
                        " cells, more than the map limit of 1e8 cells");
    if (header[2] != 255) throw Error(file, 0, "PGM: expected 8-bit pixels (maxval 255)");
    in.get();  // the single white-space character after maxval
    {          // a header that promises more pixels than the file holds: refused before allocating
        std::error_code ec;
        const auto size = static_cast<long long>(fs::file_size(path, ec));
        const long long at = static_cast<long long>(in.tellg());
        if (!ec && at >= 0 && size - at < header[0] * header[1])
            throw Error(file, 0,
                        "PGM: truncated pixel data (" + std::to_string(size - at) + " of " +
                            std::to_string(header[0] * header[1]) + " bytes)");
    }
    cv::Mat image(static_cast<int>(header[1]), static_cast<int>(header[0]), CV_8UC1);
    const auto bytes = static_cast<std::streamsize>(image.total());
    in.read(reinterpret_cast<char*>(image.data), bytes);
    if (in.gcount() != bytes)
        throw Error(file, 0,
                    "PGM: truncated pixel data (" + std::to_string(in.gcount()) + " of " +
                        std::to_string(bytes) + " bytes)");
    return image;
}

}  // namespace

MapServerMap read_map(const fs::path& yaml) {
    const std::string file = yaml.string();
    const YAML::Node doc = load_yaml_file(file);
    if (!doc.IsMap()) throw Error(file, 0, "expected a map_server YAML mapping");
    MapServerMap map;
    std::string image;
    int image_line = 0, thresh_line = 0;
    bool have_resolution = false, have_origin = false;
    for (const auto& item : doc) {
        const std::string key = item.first.Scalar();
        const int line = yaml_line(item.first);
        const YAML::Node& value = item.second;
        if (key == "image") {
            image = yaml_string(value, file, key);
            image_line = line;
        } else if (key == "resolution") {
            map.resolution = yaml_number(value, file, key);
            if (map.resolution <= 0)
                throw Error(file, line, "resolution: must be positive (metres per cell)");
            have_resolution = true;
        } else if (key == "origin") {
            const std::vector<double> o = yaml_number_list(value, file, key);
            if (o.size() != 3) throw Error(file, line, "origin: expected [x, y, yaw]");
            for (const double v : {o[0], o[1]})
                if (std::abs(v) > kMaxCoordinateM)
                    throw Error(file, line,
                                "origin: " + format_number(v) +
                                    " m is beyond the position limit of +-" +
                                    format_number(kMaxCoordinateM) + " m");
            map.origin_x = o[0];
            map.origin_y = o[1];
            map.origin_yaw = o[2];
            have_origin = true;
        } else if (key == "negate") {
            const std::string v = yaml_string(value, file, key);
            if (v != "0" && v != "1" && v != "true" && v != "false")
                throw Error(file, line, "negate: expected 0 or 1");
            map.negate = v == "1" || v == "true";
        } else if (key == "occupied_thresh") {
            map.occupied_thresh = yaml_number(value, file, key);
            thresh_line = line;
        } else if (key == "free_thresh") {
            map.free_thresh = yaml_number(value, file, key);
            thresh_line = line;
        } else if (key == "mode") {
            map.mode = yaml_string(value, file, key);
            if (map.mode != "trinary" && map.mode != "scale" && map.mode != "raw")
                throw Error(file, line, "mode: expected trinary, scale or raw");
        } else {
            throw Error(file, line, "unknown key '" + key + "'");
        }
    }
    if (image.empty()) throw Error(file, image_line, "missing 'image'");
    if (!have_resolution) throw Error(file, 0, "missing 'resolution'");
    if (!have_origin) throw Error(file, 0, "missing 'origin'");
    check_thresholds(map.free_thresh, map.occupied_thresh, file, thresh_line);

    const fs::path image_path = yaml.parent_path() / image;
    std::error_code ec;  // a name the system refuses (too long) is not found, not a crash
    if (!fs::is_regular_file(image_path, ec))
        throw Error(file, image_line, "image file not found: " + image_path.string());
    std::optional<cv::Mat> p5 = read_p5(image_path);
    const cv::Mat pixels = p5 ? *p5 : read_image_unchanged(image_path);
    if (pixels.depth() != CV_8U) throw Error(image_path.string(), 0, "expected an 8-bit map image");
    map.width = pixels.cols;
    map.height = pixels.rows;
    map.cells.resize(static_cast<std::size_t>(map.width) * map.height);
    const int channels = pixels.channels();
    const int colour = channels == 4 ? 3 : channels;  // ROS averages colour, alpha apart
    for (int j = 0; j < pixels.rows; ++j) {
        const std::uint8_t* row = pixels.ptr<std::uint8_t>(j);
        for (int i = 0; i < pixels.cols; ++i) {
            const std::uint8_t* px = row + static_cast<std::ptrdiff_t>(i) * channels;
            double sum = 0.0;
            for (int k = 0; k < colour; ++k) sum += px[k];
            // ROS also takes the last channel of a 3-channel image as alpha; only a real alpha
            // channel counts here.
            const double alpha = channels == 4 ? px[3] : 255.0;
            // Image row 0 is the top; map row 0 is the bottom (y = origin_y).
            map.cells[static_cast<std::size_t>(map.height - 1 - j) * map.width + i] =
                cell_from_pixel(sum / colour, alpha, map);
        }
    }
    return map;
}

void add_map_files(AtomicFileSet& files, const fs::path& prefix, const MapServerMap& map) {
    if (map.width <= 0 || map.height <= 0 ||
        map.cells.size() != static_cast<std::size_t>(map.width) * map.height)
        throw std::invalid_argument("write_map: width x height does not match the cells");
    if (!(map.resolution > 0) || !std::isfinite(map.resolution))
        throw std::invalid_argument("write_map: resolution must be positive");
    if (!std::isfinite(map.origin_x) || !std::isfinite(map.origin_y) ||
        !std::isfinite(map.origin_yaw))
        throw std::invalid_argument("write_map: origin must be finite");
    if (!(map.free_thresh >= 0 && map.free_thresh < map.occupied_thresh &&
          map.occupied_thresh <= 1))
        throw std::invalid_argument("write_map: need 0 <= free_thresh < occupied_thresh <= 1");

    const fs::path pgm = fs::path(prefix.string() + ".pgm");
    std::string data = "P5\n# CREATOR: monoscan " + format_number(map.resolution) + " m/pix\n" +
                       std::to_string(map.width) + " " + std::to_string(map.height) + "\n255\n";
    const std::size_t header = data.size();
    data.resize(header + map.cells.size());
    const double free_max = map.free_thresh * 100.0, occupied_min = map.occupied_thresh * 100.0;
    for (int row = 0; row < map.height; ++row) {
        for (int col = 0; col < map.width; ++col) {
            const int v = map.at(row, col);
            std::uint8_t px = kSavedUnknown;  // map_saver: unknown and in-between cells
            if (v >= 0 && v <= free_max)
                px = kSavedFree;
            else if (v >= occupied_min && v <= 100)
                px = kSavedOccupied;
            // The PGM's first row is the top of the map.
            data[header + static_cast<std::size_t>(map.height - 1 - row) * map.width + col] =
                static_cast<char>(px);
        }
    }
    const std::string yaml =
        "image: " + pgm.filename().string() +
        "\nmode: trinary\nresolution: " + format_number(map.resolution) + "\norigin: [" +
        format_number(map.origin_x) + ", " + format_number(map.origin_y) + ", " +
        format_number(map.origin_yaw) +
        "]\nnegate: 0\noccupied_thresh: " + format_number(map.occupied_thresh) +
        "\nfree_thresh: " + format_number(map.free_thresh) + "\n";
    // Image first: a YAML never names a PGM that is not there.
    files.add_text(pgm, data);
    files.add_text(fs::path(prefix.string() + ".yaml"), yaml);
}

void write_map(const fs::path& prefix, const MapServerMap& map) {
    AtomicFileSet files;
    add_map_files(files, prefix, map);
    files.commit();
}

}  // namespace monoscan::io
