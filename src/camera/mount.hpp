#pragma once
// The camera's mounting above the floor (height, pitch, roll of T_robot_camera) from a
// chessboard lying on the floor, or from (image row, measured distance) pairs. The third way,
// from a depth image's floor plane, is in floor_from_depth.hpp. Visual SLAM with cheap
// cameras 3 (the geometry that makes IPM exact), PixelLaser 2.5 (the row-to-range fit).

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "camera/calibration.hpp"
#include "camera/range_model.hpp"
#include "core/camera_model.hpp"

namespace monoscan::camera {

struct BoardMounting {
    bool ok = false;
    std::string reason;  ///< why there is no mounting (empty when ok)
    /// Height, pitch and roll from the board; yaw, x, y copied from the input camera model.
    CameraMounting mounting;
    Eigen::Isometry3d T_camera_board = Eigen::Isometry3d::Identity();
    double rms_px = 0.0;  ///< reprojection error of the board pose
};

/// Mounting from the detected corners of a board lying flat on the floor (solvePnP with the
/// camera's intrinsics and distortion). The board's plane is the floor; its thickness is
/// ignored. The robot frame's origin is below the camera, so only height, pitch and roll follow.
BoardMounting mount_from_board_corners(const std::vector<cv::Point2f>& corners,
                                       const ChessboardSpec& board, const CameraModel& camera);

/// The same, detecting the board in `image` first (ok = false when it is not found).
BoardMounting mount_from_board_image(const cv::Mat& image, const ChessboardSpec& board,
                                     const CameraModel& camera);

struct PairsMounting {
    bool ok = false;
    std::string reason;  ///< why there is no mounting (empty when ok)
    /// Height and pitch fitted through the camera model; roll is not observable from one
    /// column and is kept from the input camera model (as are yaw, x, y).
    CameraMounting mounting;
    RowRangeFit empirical;            ///< D = m / (row - horizon) + b fitted to the same pairs
    std::vector<double> residuals_m;  ///< model range minus measured distance, per pair
    double rms_m = 0.0;
};

/// Mounting from >= 5 (image row, measured floor distance) pairs taken in image column
/// `column` (the distance is from the point on the floor below the camera). Fits the
/// empirical D = m / (row - horizon) + b, derives height and pitch from it with the camera's
/// intrinsics, then refines them by Gauss-Newton through the full camera model (distortion
/// included). Degenerate pairs (too few, all at one row, not a floor) give ok = false.
PairsMounting mount_from_row_distances(const std::vector<std::pair<double, double>>& row_distance,
                                       const CameraModel& camera, double column);

}  // namespace monoscan::camera
