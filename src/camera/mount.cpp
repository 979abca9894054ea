#include "camera/mount.hpp"

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "camera/floor_from_depth.hpp"

namespace monoscan::camera {

BoardMounting mount_from_board_corners(const std::vector<cv::Point2f>& corners,
                                       const ChessboardSpec& board, const CameraModel& camera) {
    board.validate();
    camera.validate();
    BoardMounting result;
    result.mounting = camera.mounting;
    if (corners.size() != static_cast<std::size_t>(board.cols * board.rows)) {
        result.reason = "expected " + std::to_string(board.cols * board.rows) +
                        " board corners, got " + std::to_string(corners.size());
        return result;
    }
    const std::vector<cv::Point3f> object = board.object_points();
    const cv::Matx33d K = camera_matrix(camera);
    const cv::Mat D = distortion_vector(camera);
    cv::Mat rvec, tvec;
    if (!cv::solvePnP(object, corners, K, D, rvec, tvec, false, cv::SOLVEPNP_IPPE)) {
        result.reason = "solvePnP found no board pose";
        return result;
    }
    cv::solvePnPRefineLM(object, corners, K, D, rvec, tvec);
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object, rvec, tvec, K, D, projected);
    double sq = 0.0;
    for (std::size_t i = 0; i < projected.size(); ++i) {
        const cv::Point2f d = projected[i] - corners[i];
        sq += d.dot(d);
    }
    result.rms_px = std::sqrt(sq / static_cast<double>(projected.size()));

    cv::Matx33d R;
    cv::Rodrigues(rvec, R);
    Eigen::Matrix3d R_camera_board;
    cv::cv2eigen(cv::Mat(R), R_camera_board);
    Eigen::Vector3d t_camera_board;
    cv::cv2eigen(tvec, t_camera_board);
    result.T_camera_board.linear() = R_camera_board;
    result.T_camera_board.translation() = t_camera_board;
    // The board's z axis is the floor's normal; orient it toward the camera (the origin).
    Eigen::Vector3d normal = R_camera_board.col(2);
    double offset = -normal.dot(t_camera_board);
    if (offset < 0) normal = -normal, offset = -offset;
    if (-normal.y() <= 0.0) {
        result.reason = "the board's plane is not below the camera (is the board on the floor?)";
        return result;
    }
    result.mounting = mounting_from_floor_plane(normal, offset, camera.mounting);
    result.ok = true;
    return result;
}

BoardMounting mount_from_board_image(const cv::Mat& image, const ChessboardSpec& board,
                                     const CameraModel& camera) {
    const auto corners = find_chessboard(image, board);
    if (!corners) {
        BoardMounting none;
        none.mounting = camera.mounting;
        none.reason = "no " + std::to_string(board.cols) + "x" + std::to_string(board.rows) +
                      " chessboard found in the image";
        return none;
    }
    return mount_from_board_corners(*corners, board, camera);
}

PairsMounting mount_from_row_distances(const std::vector<std::pair<double, double>>& row_distance,
                                       const CameraModel& camera, double column) {
    camera.validate();
    PairsMounting result;
    result.mounting = camera.mounting;
    if (row_distance.size() < 5) {
        result.reason =
            "need at least 5 (row, distance) pairs, got " + std::to_string(row_distance.size());
        return result;
    }
    result.empirical = fit_row_range(row_distance);
    if (!result.empirical.ok) {
        result.reason = result.empirical.reason;
        return result;
    }
    // For a pinhole camera the empirical fit is exact: horizon = cy - fy tan(pitch),
    // b = -h tan(pitch), m = h fy (1 + tan^2(pitch)); that gives the starting point.
    const double tan_pitch = (camera.cy - result.empirical.horizon_row) / camera.fy;
    Eigen::Vector2d x(result.empirical.m / (camera.fy * (1.0 + tan_pitch * tan_pitch)),
                      std::atan(tan_pitch));  // (height, pitch)

    auto residuals = [&](const Eigen::Vector2d& hp, Eigen::VectorXd& r) {
        CameraModel c = camera;
        c.mounting.height_m = hp[0], c.mounting.pitch_rad = hp[1];
        r.resize(static_cast<Eigen::Index>(row_distance.size()));
        for (std::size_t i = 0; i < row_distance.size(); ++i)
            r[static_cast<Eigen::Index>(i)] =
                floor_range(c, {column, row_distance[i].first}) - row_distance[i].second;
        return r.allFinite();
    };
    Eigen::VectorXd r, r_step;
    if (!(x[0] > 0) || !residuals(x, r)) {
        result.reason = "the pairs imply no camera above the floor (check rows and distances)";
        return result;
    }
    // Gauss-Newton with step halving, numerical Jacobian.
    for (int it = 0; it < 50; ++it) {
        Eigen::MatrixXd J(r.size(), 2);
        bool jacobian_ok = true;
        for (int k = 0; k < 2 && jacobian_ok; ++k) {
            Eigen::Vector2d xp = x;
            const double h = k == 0 ? 1e-6 : 1e-7;
            xp[k] += h;
            jacobian_ok = residuals(xp, r_step);
            J.col(k) = (r_step - r) / h;
        }
        if (!jacobian_ok) break;
        const Eigen::Vector2d step = (J.transpose() * J).ldlt().solve(-J.transpose() * r);
        double scale = 1.0;
        bool improved = false;
        for (int tries = 0; tries < 20 && !improved; ++tries, scale *= 0.5) {
            const Eigen::Vector2d next = x + scale * step;
            if (next[0] > 0 && std::abs(next[1]) < 1.5 && residuals(next, r_step) &&
                r_step.squaredNorm() < r.squaredNorm()) {
                x = next, r = r_step, improved = true;
            }
        }
        if (!improved || step.norm() < 1e-12) break;
    }
    result.mounting.height_m = x[0];
    result.mounting.pitch_rad = x[1];
    result.residuals_m.assign(r.data(), r.data() + r.size());
    result.rms_m = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
    result.ok = true;
    return result;
}

}  // namespace monoscan::camera
