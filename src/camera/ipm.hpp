#pragma once
// Inverse perspective mapping beyond single points (Visual SLAM with cheap cameras 3): the
// horizon row, the range seen by each image row and its uncertainty, the floor homography and
// a bird's-eye view of the floor, and the range at which one pixel covers more floor than a
// grid cell (the paper's argument for cutting off far floor points). Pixel <-> floor point is
// in floor_projection.hpp; all of these use the same CameraModel conventions.

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/camera_model.hpp"

namespace monoscan::camera {

/// The image row (possibly fractional, possibly outside the image) of the horizon in image
/// column `column`: rows below it see the floor. nullopt when the column has no horizon (the
/// camera looks straight down or up, or the horizon is far outside the image).
std::optional<double> horizon_row(const CameraModel& camera, double column);

/// One row of the range table (camera-info): what one image row sees in a column.
struct RowRange {
    int row = 0;
    double range_m = 0.0;      ///< floor_range() of the pixel; +inf at or above the horizon
    double sigma_m = 0.0;      ///< range error for sigma_px error in the row
    double footprint_m = 0.0;  ///< floor length covered by one pixel along the column
};

/// The table for every `step`-th row of `column`, from the bottom row up to the horizon.
std::vector<RowRange> range_table(const CameraModel& camera, double column, double sigma_px = 1.0,
                                  int step = 1);

/// The largest range at which one pixel in `column` still covers at most `cell_m` of floor
/// along the column; beyond it one pixel spans more than a grid cell (Visual SLAM with cheap
/// cameras 3: the cutoff for far floor points). nullopt when even the bottom row's pixel is
/// larger than a cell, or the column sees no floor.
std::optional<double> cutoff_range(const CameraModel& camera, double column, double cell_m);

/// The homography H taking floor points (x, y, 1) of the robot frame (metres) to undistorted
/// pixels of the camera: valid for an image undistorted with the same intrinsics (see
/// Undistorter) or a camera without distortion.
cv::Matx33d floor_homography(const CameraModel& camera);

/// A bird's-eye view of the floor: rows run from far (top) to near (bottom), columns from left
/// (+y) to right (-y), `metres_per_pixel` per output pixel, x in [x_min_m, x_max_m] and
/// y in [-half_width_m, half_width_m]. Maps are computed once through floor_to_pixel (so lens
/// distortion is handled exactly), so one cv::remap per frame makes the view.
struct BirdsEyeConfig {
    double metres_per_pixel = 0.01;
    double x_min_m = 0.3;
    double x_max_m = 4.0;
    double half_width_m = 2.0;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

class BirdsEyeView {
  public:
    BirdsEyeView(const CameraModel& camera, const BirdsEyeConfig& cfg = {});
    /// The view of a raw camera image (same size as the camera model); pixels that see no
    /// floor of the image are black.
    void apply(const cv::Mat& image, cv::Mat& out) const;
    cv::Size size() const { return map1_.size(); }
    /// Floor point (robot frame) at the centre of output pixel (col, row), and back.
    Eigen::Vector2d floor_point(double col, double row) const;
    Eigen::Vector2d pixel_of(const Eigen::Vector2d& floor_point) const;

  private:
    BirdsEyeConfig cfg_;
    cv::Mat map1_, map2_;
};

/// Floor coordinates (robot frame x, y in metres, CV_32FC2) of every pixel of the camera;
/// NaN where the pixel sees no floor. The per-pixel IPM as a lookup table.
cv::Mat floor_coordinates(const CameraModel& camera);

}  // namespace monoscan::camera
