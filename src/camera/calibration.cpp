#include "camera/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace monoscan::camera {

void ChessboardSpec::validate() const {
    if (cols < 2 || rows < 2)
        throw std::invalid_argument("board: needs at least 2x2 inner corners (cols x rows)");
    if (!(square_m > 0.0) || !std::isfinite(square_m))
        throw std::invalid_argument("board: square_m must be a positive number of metres");
}

ChessboardSpec ChessboardSpec::parse(const std::string& text, double square_m) {
    static const std::regex pattern(R"(\s*(\d{1,4})\s*[xX]\s*(\d{1,4})\s*)");
    std::smatch m;
    if (!std::regex_match(text, m, pattern))
        throw std::invalid_argument("board must be <cols>x<rows> inner corners, e.g. 9x6 (got '" +
                                    text + "')");
    ChessboardSpec spec{std::stoi(m[1]), std::stoi(m[2]), square_m};
    spec.validate();
    return spec;
}

std::vector<cv::Point3f> ChessboardSpec::object_points() const {
    std::vector<cv::Point3f> points;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            points.emplace_back(static_cast<float>(c * square_m), static_cast<float>(r * square_m),
                                0.0f);
    return points;
}

void CalibrationConfig::validate() const {
    if (min_views < 1) throw std::invalid_argument("calibration: min_views must be >= 1");
    if (subpix_half_window_px < 1)
        throw std::invalid_argument("calibration: subpix_half_window_px < 1");
    if (!(outlier_factor == 0.0 || outlier_factor > 1.0))
        throw std::invalid_argument("calibration: outlier_factor must be 0 (off) or > 1");
}

const char* to_string(ViewStatus status) {
    switch (status) {
        case ViewStatus::kUsed:
            return "used";
        case ViewStatus::kBoardNotFound:
            return "board not found";
        case ViewStatus::kSizeMismatch:
            return "image size differs";
        case ViewStatus::kOutlier:
            return "rejected (reprojection error)";
    }
    return "?";
}

int CalibrationResult::used_views() const {
    return static_cast<int>(std::count_if(
        views.begin(), views.end(), [](const auto& v) { return v.status == ViewStatus::kUsed; }));
}

cv::Matx33d camera_matrix(const CameraModel& camera) {
    return {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
}

cv::Mat distortion_vector(const CameraModel& camera) {
    cv::Mat d(1, 5, CV_64F);
    for (int i = 0; i < 5; ++i) d.at<double>(i) = camera.distortion[static_cast<std::size_t>(i)];
    return d;
}

std::optional<std::vector<cv::Point2f>> find_chessboard(const cv::Mat& image,
                                                        const ChessboardSpec& board,
                                                        int subpix_half_window_px) {
    board.validate();
    cv::Mat gray;
    if (image.channels() == 1)
        gray = image;
    else
        cv::cvtColor(image, gray, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> corners;
    const int flags =
        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
    if (!cv::findChessboardCorners(gray, {board.cols, board.rows}, corners, flags))
        return std::nullopt;
    // The search window must not reach the neighbouring corners (small or distant boards):
    // a half side of at most 0.6 of the smallest corner spacing.
    double spacing = 1e9;
    for (int r = 0; r < board.rows; ++r)
        for (int c = 0; c + 1 < board.cols; ++c) {
            const cv::Point2f d = corners[r * board.cols + c + 1] - corners[r * board.cols + c];
            spacing = std::min(spacing, std::sqrt(static_cast<double>(d.dot(d))));
        }
    const int half = std::clamp(static_cast<int>(0.6 * spacing), 2, subpix_half_window_px);
    cv::cornerSubPix(gray, corners, {half, half}, {-1, -1},
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-4));
    return corners;
}

namespace {

// One calibrateCamera run over the views marked kUsed; fills camera, per-view and total rms.
void run_calibration(CalibrationResult& result, cv::Size size, const ChessboardSpec& board,
                     const CalibrationConfig& cfg) {
    const std::vector<cv::Point3f> object = board.object_points();
    std::vector<std::vector<cv::Point3f>> object_points;
    std::vector<std::vector<cv::Point2f>> image_points;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < result.views.size(); ++i)
        if (result.views[i].status == ViewStatus::kUsed) {
            object_points.push_back(object);
            image_points.push_back(result.views[i].corners);
            index.push_back(i);
        }
    cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D = cv::Mat::zeros(1, 5, CV_64F);
    std::vector<cv::Mat> rvecs, tvecs;
    int flags = 0;
    if (cfg.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
    cv::calibrateCamera(object_points, image_points, size, K, D, rvecs, tvecs, flags);

    double total_sq = 0.0;
    std::size_t total_n = 0;
    for (std::size_t k = 0; k < index.size(); ++k) {
        std::vector<cv::Point2f> projected;
        cv::projectPoints(object, rvecs[k], tvecs[k], K, D, projected);
        double sq = 0.0;
        for (std::size_t j = 0; j < projected.size(); ++j) {
            const cv::Point2f d = projected[j] - image_points[k][j];
            sq += d.dot(d);
        }
        result.views[index[k]].rms_px = std::sqrt(sq / static_cast<double>(projected.size()));
        total_sq += sq, total_n += projected.size();
    }
    result.rms_px = std::sqrt(total_sq / static_cast<double>(total_n));
    CameraModel& cam = result.camera;
    cam.width = size.width, cam.height = size.height;
    cam.fx = K.at<double>(0, 0), cam.fy = K.at<double>(1, 1);
    cam.cx = K.at<double>(0, 2), cam.cy = K.at<double>(1, 2);
    for (int i = 0; i < 5; ++i) cam.distortion[static_cast<std::size_t>(i)] = D.at<double>(i);
}

}  // namespace

CalibrationResult calibrate_from_corners(const std::vector<std::vector<cv::Point2f>>& corners,
                                         cv::Size image_size, const ChessboardSpec& board,
                                         const CalibrationConfig& cfg) {
    board.validate();
    cfg.validate();
    CalibrationResult result;
    const auto expected = static_cast<std::size_t>(board.cols * board.rows);
    for (const auto& c : corners) {
        CalibrationView view;
        view.corners = c;
        view.status = c.size() == expected ? ViewStatus::kUsed : ViewStatus::kBoardNotFound;
        result.views.push_back(std::move(view));
    }
    auto enough = [&] {
        if (result.used_views() >= cfg.min_views) return true;
        result.reason = "a " + std::to_string(board.cols) + "x" + std::to_string(board.rows) +
                        " board was found in " + std::to_string(result.used_views()) + " of " +
                        std::to_string(corners.size()) + " views; need at least " +
                        std::to_string(cfg.min_views) +
                        " (check the board size: inner corners, cols x rows)";
        return false;
    };
    if (!enough()) return result;
    run_calibration(result, image_size, board, cfg);

    if (cfg.outlier_factor > 0.0) {
        std::vector<double> errors;
        for (const auto& v : result.views)
            if (v.status == ViewStatus::kUsed) errors.push_back(v.rms_px);
        std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
        const double limit = cfg.outlier_factor * errors[errors.size() / 2];
        bool rejected = false;
        for (auto& v : result.views)
            if (v.status == ViewStatus::kUsed && v.rms_px > limit)
                v.status = ViewStatus::kOutlier, rejected = true;
        if (rejected) {
            if (!enough()) return result;
            run_calibration(result, image_size, board, cfg);
        }
    }
    result.ok = true;
    return result;
}

CalibrationResult calibrate(const std::vector<cv::Mat>& images, const ChessboardSpec& board,
                            const CalibrationConfig& cfg) {
    board.validate();
    cfg.validate();
    if (images.empty()) {
        CalibrationResult none;
        none.reason = "no images";
        return none;
    }
    const cv::Size size = images.front().size();
    std::vector<std::vector<cv::Point2f>> corners(images.size());
    std::vector<bool> size_mismatch(images.size(), false);
    for (std::size_t i = 0; i < images.size(); ++i) {
        if (images[i].size() != size) {
            size_mismatch[i] = true;
            continue;
        }
        if (auto found = find_chessboard(images[i], board, cfg.subpix_half_window_px))
            corners[i] = std::move(*found);
    }
    CalibrationResult result = calibrate_from_corners(corners, size, board, cfg);
    for (std::size_t i = 0; i < images.size(); ++i)
        if (size_mismatch[i]) result.views[i].status = ViewStatus::kSizeMismatch;
    return result;
}

}  // namespace monoscan::camera
