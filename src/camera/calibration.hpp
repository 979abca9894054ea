#pragma once
// Intrinsic calibration from chessboard views (Visual SLAM with cheap cameras 3: calibrate,
// then undistort): OpenCV's chessboard detector with sub-pixel corner refinement, then
// cv::calibrateCamera with the 5-term distortion model (k1, k2, p1, p2, k3). Views whose board is
// not found are flagged and skipped; views whose reprojection error is far above the others'
// can be rejected as outliers and the calibration rerun without them.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/camera_model.hpp"

namespace monoscan::camera {

/// A chessboard given by its inner corners (OpenCV's pattern size) and square side.
struct ChessboardSpec {
    int cols = 9;             ///< inner corners per row
    int rows = 6;             ///< inner corners per column
    double square_m = 0.025;  ///< side of one square, metres

    /// Parses "<cols>x<rows>" (e.g. "9x6"); throws std::invalid_argument when it does not
    /// parse or the board is impossible.
    static ChessboardSpec parse(const std::string& cols_x_rows, double square_m);
    /// Throws std::invalid_argument naming the field when a value is impossible.
    void validate() const;
    /// The corners in the board frame (z = 0 plane, x along cols, y along rows), metres,
    /// in the order cv::findChessboardCorners returns them.
    std::vector<cv::Point3f> object_points() const;
};

struct CalibrationConfig {
    int min_views = 3;  ///< fewer usable views than this: no calibration
    /// Half side of cornerSubPix's search window (OpenCV's calibration sample uses 11, and the
    /// reference intrinsics of its sample views are reproduced with it).
    int subpix_half_window_px = 11;
    bool fix_aspect_ratio = false;  ///< force fx = fy (OpenCV's CALIB_FIX_ASPECT_RATIO)
    /// Views whose rms reprojection error exceeds this many times the median view's are
    /// rejected and the calibration rerun (once); 0 disables outlier rejection.
    double outlier_factor = 0.0;

    void validate() const;  ///< throws std::invalid_argument naming the field
};

enum class ViewStatus {
    kUsed,
    kBoardNotFound,  ///< the detector found no board of the given size
    kSizeMismatch,   ///< the image size differs from the first image's
    kOutlier,        ///< rejected for its reprojection error
};
const char* to_string(ViewStatus status);

struct CalibrationView {
    ViewStatus status = ViewStatus::kBoardNotFound;
    double rms_px = 0.0;               ///< rms reprojection error of this view's corners
    std::vector<cv::Point2f> corners;  ///< detected corners (empty if not found)
};

struct CalibrationResult {
    bool ok = false;
    std::string reason;  ///< why there is no calibration (empty when ok)
    CameraModel camera;  ///< intrinsics and distortion (mounting left at its defaults)
    std::vector<CalibrationView> views;  ///< one per input image, in input order
    /// rms reprojection error over all corners of the used views (what OpenCV's calibration
    /// sample reports as avg_reprojection_error).
    double rms_px = 0.0;
    int used_views() const;
};

/// The board's inner corners in a greyscale or colour image, refined to sub-pixel accuracy;
/// nullopt when no board of that size is found.
std::optional<std::vector<cv::Point2f>> find_chessboard(const cv::Mat& image,
                                                        const ChessboardSpec& board,
                                                        int subpix_half_window_px = 11);

/// Calibrates from the views (all of one camera, same size). Returns ok = false with a reason
/// when fewer than cfg.min_views boards are found.
CalibrationResult calibrate(const std::vector<cv::Mat>& images, const ChessboardSpec& board,
                            const CalibrationConfig& cfg = {});

/// The same from corners already detected (one vector per view, empty = not found).
CalibrationResult calibrate_from_corners(const std::vector<std::vector<cv::Point2f>>& corners,
                                         cv::Size image_size, const ChessboardSpec& board,
                                         const CalibrationConfig& cfg = {});

/// OpenCV matrices <-> CameraModel intrinsics.
cv::Matx33d camera_matrix(const CameraModel& camera);
cv::Mat distortion_vector(const CameraModel& camera);  ///< 1x5, CV_64F

}  // namespace monoscan::camera
