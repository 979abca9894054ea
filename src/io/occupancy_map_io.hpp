#pragma once
// Occupancy grids <-> ROS map_server maps (map_server.hpp), and the map files `map` writes:
// `<prefix>.yaml` + `<prefix>.pgm` (map_server) and `<prefix>.png` (a picture of the map).
// Probabilities: a grid cell with log-odds 0 (never observed) is -1 (unknown), others are
// round(100 p). Reading back, -1 is unknown and v in 0..100 becomes p = v / 100 clamped to
// [0.01, 0.99] (so 50 reads as unknown, as map_server's thresholds would treat it).

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "io/atomic_file.hpp"
#include "io/map_server.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"

namespace monoscan::io {

/// The thresholds and resolution are taken from `config`.
MapServerMap to_map_server(const mapping::OccupancyGrid& grid,
                           const mapping::MappingConfig& config);

/// Throws monoscan::Error(source) when the map is rotated (origin yaw != 0), empty, or its
/// cells do not match width * height.
mapping::OccupancyGrid from_map_server(const MapServerMap& map, const std::string& source);

/// The map's resolution and occupied / free thresholds as a mapping config (other fields
/// default).
mapping::MappingConfig config_of(const MapServerMap& map);

struct LoadedMap {
    mapping::OccupancyGrid grid;
    mapping::MappingConfig config;  ///< resolution and thresholds of the file
};

/// Reads a map_server YAML (and its image) into a grid.
LoadedMap read_occupancy_map(const std::filesystem::path& yaml);

/// Writes `<prefix>.yaml`, `<prefix>.pgm` and `<prefix>.png`, each atomically. The PNG is a
/// picture (io/map_picture): the known part plus 1 m, a scale bar and a legend, and `path` (the
/// poses the map was made from) with its start and end marked when given; the YAML and PGM
/// hold the whole grid.
void write_occupancy_map(const std::filesystem::path& prefix, const mapping::OccupancyGrid& grid,
                         const mapping::MappingConfig& config,
                         const std::vector<Eigen::Vector2d>& path = {});
/// The same three files staged in `files` (written under temporary names, not yet in place),
/// so that a command's other outputs go into place with them at files.commit() (`slam`'s
/// trajectory).
void add_occupancy_map(AtomicFileSet& files, const std::filesystem::path& prefix,
                       const mapping::OccupancyGrid& grid, const mapping::MappingConfig& config,
                       const std::vector<Eigen::Vector2d>& path = {});

}  // namespace monoscan::io
