#pragma once
// Pictures of grids and what moves on them: occupancy maps (white free, black occupied, grey
// unknown; north up), paths and trajectories, particle clouds coloured by weight (PixelLaser
// Fig. 6: bright green likeliest, red least likely). `scale` is pixels per cell.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/pose2.hpp"
#include "mapping/grid_geometry.hpp"
#include "mapping/log_odds_update.hpp"

namespace monoscan::io {

/// BGR image, `scale` pixels per cell, row 0 at the top (largest y).
cv::Mat render_grid(const mapping::OccupancyGrid& grid, int scale);

/// The pixel of a world point in an image made by render_grid with the same scale.
cv::Point2d to_pixel(const mapping::GridGeometry& geometry, int scale, const Eigen::Vector2d& p);

/// A polyline through world points.
void draw_polyline(cv::Mat& image, const mapping::GridGeometry& geometry, int scale,
                   const std::vector<Eigen::Vector2d>& points, const cv::Scalar& bgr,
                   int thickness = 1);

/// Particles as short heading ticks, coloured red (lowest weight) to bright green (highest).
void draw_particles(cv::Mat& image, const mapping::GridGeometry& geometry, int scale,
                    const std::vector<Pose2>& poses, const std::vector<double>& weights);

/// A pose as a circle with a heading line.
void draw_pose(cv::Mat& image, const mapping::GridGeometry& geometry, int scale, const Pose2& pose,
               const cv::Scalar& bgr, double radius_m);

}  // namespace monoscan::io
