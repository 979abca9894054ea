#include "io/occupancy_map_io.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/map_picture.hpp"
#include "io/map_render.hpp"

namespace monoscan::io {

MapServerMap to_map_server(const mapping::OccupancyGrid& grid,
                           const mapping::MappingConfig& config) {
    MapServerMap map;
    const mapping::GridGeometry& g = grid.geometry();
    map.resolution = g.resolution();
    map.origin_x = g.origin().x();
    map.origin_y = g.origin().y();
    map.occupied_thresh = config.occupied_thresh;
    map.free_thresh = config.free_thresh;
    map.width = g.width();
    map.height = g.height();
    map.cells.resize(g.cell_count());
    for (std::size_t k = 0; k < map.cells.size(); ++k) {
        const float l = grid.cells()[k];
        map.cells[k] = l == 0.0f ? std::int8_t{-1}
                                 : static_cast<std::int8_t>(
                                       std::lround(100.0 * mapping::probability_from_log_odds(l)));
    }
    return map;
}

mapping::OccupancyGrid from_map_server(const MapServerMap& map, const std::string& source) {
    if (map.origin_yaw != 0.0)
        throw Error(source, 0, "rotated maps (origin yaw != 0) are not supported");
    if (map.width <= 0 || map.height <= 0) throw Error(source, 0, "the map is empty");
    if (map.cells.size() != static_cast<std::size_t>(map.width) * map.height)
        throw Error(source, 0, "map cells do not match width x height");
    if (!(map.resolution > 0.0)) throw Error(source, 0, "resolution must be > 0");
    mapping::OccupancyGrid grid(
        mapping::GridGeometry(map.resolution, {map.origin_x, map.origin_y}, map.width, map.height),
        0.0f);
    for (std::size_t k = 0; k < map.cells.size(); ++k) {
        const int v = map.cells[k];
        if (v < 0) continue;  // unknown
        if (v > 100) throw Error(source, 0, "cell value above 100");
        const double p = std::clamp(v / 100.0, 0.01, 0.99);
        grid.cells()[k] = mapping::log_odds_from_probability(p);
    }
    return grid;
}

mapping::MappingConfig config_of(const MapServerMap& map) {
    mapping::MappingConfig c;
    c.resolution_m = map.resolution;
    c.occupied_thresh = map.occupied_thresh;
    c.free_thresh = map.free_thresh;
    return c;
}

LoadedMap read_occupancy_map(const std::filesystem::path& yaml) {
    const MapServerMap map = read_map(yaml);
    LoadedMap loaded{from_map_server(map, yaml.string()), config_of(map)};
    try {
        loaded.config.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(yaml.string(), 0, e.what());
    }
    return loaded;
}

void write_occupancy_map(const std::filesystem::path& prefix, const mapping::OccupancyGrid& grid,
                         const mapping::MappingConfig& config,
                         const std::vector<Eigen::Vector2d>& path) {
    // The .pgm, .yaml and .png go into place together: a killed run leaves the earlier three.
    AtomicFileSet files;
    add_occupancy_map(files, prefix, grid, config, path);
    files.commit();
}

void add_occupancy_map(AtomicFileSet& files, const std::filesystem::path& prefix,
                       const mapping::OccupancyGrid& grid, const mapping::MappingConfig& config,
                       const std::vector<Eigen::Vector2d>& path) {
    if (grid.geometry().cell_count() == 0)
        throw Error(prefix.string(), 0, "the map is empty (no scan was inserted)");
    add_map_files(files, prefix, to_map_server(grid, config));
    std::filesystem::path png = prefix;
    png += ".png";
    // The picture: the known part plus 1 m, a scale bar, a legend, the path with its ends.
    MapPicture pic = map_picture(grid, 1.0, path);
    auto legend = map_legend_cells();
    if (!path.empty()) {
        draw_polyline(pic.image, pic.view, pic.scale, path, {200, 120, 0}, 1);
        draw_start_end(pic.image, pic.view, pic.scale, path.front(), path.back(), {0, 160, 0},
                       {255, 0, 255});
        legend.insert(legend.end(), {{cv::Scalar(200, 120, 0), "robot path"},
                                     {cv::Scalar(0, 160, 0), "start (circle)"},
                                     {cv::Scalar(255, 0, 255), "end (square)"}});
    }
    files.add_image(png, finish_map_picture(pic, legend));
}

}  // namespace monoscan::io
