#pragma once
// Map pictures that read at a glance (map, localize, plan and drive PNGs): only the known part
// of the grid plus a margin (a log's grid is mostly unknown around the building), enough
// pixels per cell for the particles and the path to show, and under the map a band with a
// scale bar and a legend that cover nothing. Draw on `image` with io/map_render's functions,
// passing `view` and `scale`; then finish_map_picture adds the band.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/pose2.hpp"
#include "mapping/grid_geometry.hpp"
#include "mapping/log_odds_update.hpp"

namespace monoscan::io {

struct MapPicture {
    mapping::GridGeometry view;  ///< the cells shown (a window of the grid's, same resolution)
    int scale = 1;               ///< pixels per cell
    cv::Mat image;               ///< BGR, render_grid of the window
};

/// The window: the extent of the walls (cells with log-odds > 0, or every known cell when
/// there is none) along x and along y without the outermost 0.5 % of them on each side, and
/// of `include` (points that will be drawn: path, start, goal), grown by margin_m each side; the
/// whole grid when nothing is known. The scale is the largest of 1..8 pixels per cell that keeps
/// the longer side within max_px.
MapPicture map_picture(const mapping::OccupancyGrid& grid, double margin_m,
                       const std::vector<Eigen::Vector2d>& include = {}, int max_px = 1000);

/// The colours the map itself uses, for legends.
std::vector<std::pair<cv::Scalar, std::string>> map_legend_cells();

/// The picture with a white band below it: a scale bar (a round length near a fifth of the
/// width) and the legend entries (colour swatch and label) in rows.
cv::Mat finish_map_picture(const MapPicture& picture,
                           const std::vector<std::pair<cv::Scalar, std::string>>& legend);

/// A start (filled circle) and end (filled square) marker with a black rim, radius_px.
void draw_start_end(cv::Mat& image, const mapping::GridGeometry& view, int scale,
                    const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                    const cv::Scalar& start_bgr, const cv::Scalar& end_bgr, int radius_px = 6);

/// One particle-filter step over `base` (a copy is drawn on): the estimated track so far, the
/// particles coloured by weight, the true pose when known and the estimate, the track's start
/// and the estimate marked, finished with the legend of all of it.
cv::Mat particle_step_picture(const MapPicture& base, const std::vector<Eigen::Vector2d>& track,
                              const std::vector<Pose2>& particles,
                              const std::vector<double>& weights, const std::optional<Pose2>& truth,
                              const Pose2& estimate);

}  // namespace monoscan::io
