#pragma once
// ROS map_server maps: a YAML file (image, resolution, origin, negate, occupied_thresh,
// free_thresh, mode) and a PGM image. In memory the map is a ROS nav_msgs/OccupancyGrid:
// cells row-major with row 0 at the bottom (y = origin.y), values -1 unknown, 0..100 occupied %.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace monoscan::io {

struct MapServerMap {
    double resolution = 0.05;  ///< metres per cell
    double origin_x = 0.0;     ///< metres, pose of the lower-left cell corner
    double origin_y = 0.0;
    double origin_yaw = 0.0;  ///< radians
    bool negate = false;
    double occupied_thresh = 0.65;
    double free_thresh = 0.196;
    std::string mode = "trinary";  ///< trinary | scale | raw
    int width = 0;                 ///< cells
    int height = 0;
    std::vector<std::int8_t> cells;  ///< width*height, row 0 = bottom

    std::int8_t at(int row, int col) const {
        return cells[static_cast<std::size_t>(row) * width + col];
    }
};

/// Reads `<map>.yaml` and the image it names (relative to the YAML's folder; PGM, PNG or any
/// 8-bit format OpenCV decodes). Pixels are interpreted exactly as ROS map_server's
/// image_loader does: the mean of the colour channels c (255 - c when negate), p = (255 - c) /
/// 255; p > occupied_thresh -> 100, p < free_thresh -> 0, otherwise -1 (trinary, or a fully
/// transparent pixel) or, in scale mode, int(99 * (p - free_thresh) / (occupied_thresh -
/// free_thresh)); raw mode stores c itself (as a signed byte, like map_server). Keys: image,
/// resolution and origin are required, negate (0), occupied_thresh (0.65), free_thresh (0.196) and
/// mode (trinary) optional; any other key, a resolution <= 0, thresholds outside 0 <= free <
/// occupied <= 1, a missing or undecodable image is a monoscan::Error naming the file and line.
MapServerMap read_map(const std::filesystem::path& yaml);
/// Writes `<prefix>.yaml` and `<prefix>.pgm` (binary P5), atomically, as ROS map_saver does:
/// cells 0..free_thresh*100 -> 254 (free), occupied_thresh*100..100 -> 0 (occupied), anything
/// else (unknown, in between) -> 205; the YAML says mode trinary, negate 0 and the map's
/// thresholds, so read_map gives back 0 / 100 / -1. Throws std::invalid_argument on a map
/// whose size, resolution, origin or thresholds are impossible.
void write_map(const std::filesystem::path& prefix, const MapServerMap& map);
class AtomicFileSet;
/// write_map's two files added to `files` (committed together with the caller's others).
void add_map_files(AtomicFileSet& files, const std::filesystem::path& prefix,
                   const MapServerMap& map);

}  // namespace monoscan::io
