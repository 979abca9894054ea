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

/// Reads `<map>.yaml` and the image it names (relative to the YAML's folder).
MapServerMap read_map(const std::filesystem::path& yaml);
/// Writes `<prefix>.yaml` and `<prefix>.pgm`, atomically.
void write_map(const std::filesystem::path& prefix, const MapServerMap& map);

}  // namespace monoscan::io
