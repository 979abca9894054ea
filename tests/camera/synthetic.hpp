#pragma once
// Ground-truth test images rendered from a CameraModel: depth images of a floor with a wall and
// a box, and chessboards lying on the floor. Test-only helpers.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/camera_model.hpp"

namespace monoscan::camera::test {

/// Depth (CV_16U, metres = value * scale) of the floor z = 0 of the camera's robot frame, a wall
/// x = wall_x_m (if > 0) and, if box_m > 0, a box of that height occupying
/// x in [1.5, 2.0], y in [-0.3, 0.3]. Gaussian noise of noise_m (seeded); 0 beyond 10 m.
inline cv::Mat render_depth(const CameraModel& cam, double scale, double noise_m,
                            double wall_x_m = 4.0, double box_m = 0.0, std::uint32_t seed = 7) {
    const Eigen::Isometry3d T = cam.T_robot_camera();
    const Eigen::Vector3d o = T.translation();
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noise_m);
    cv::Mat depth(cam.height, cam.width, CV_16UC1, cv::Scalar(0));
    for (int v = 0; v < cam.height; ++v)
        for (int u = 0; u < cam.width; ++u) {
            const Eigen::Vector3d r = cam.ray({u, v});  // z = 1: the parameter is the depth
            const Eigen::Vector3d d = T.linear() * r;
            double t = std::numeric_limits<double>::infinity();
            if (d.z() < -1e-9) t = -o.z() / d.z();
            if (wall_x_m > 0 && d.x() > 1e-9) t = std::min(t, (wall_x_m - o.x()) / d.x());
            if (box_m > 0) {  // slab test against the axis-aligned box
                const Eigen::Vector3d lo(1.5, -0.3, 0.0), hi(2.0, 0.3, box_m);
                double t0 = 0, t1 = 1e9;
                for (int k = 0; k < 3; ++k) {
                    if (std::abs(d[k]) < 1e-12) {
                        if (o[k] < lo[k] || o[k] > hi[k]) t0 = 2e9;
                        continue;
                    }
                    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
                    if (a > b) std::swap(a, b);
                    t0 = std::max(t0, a), t1 = std::min(t1, b);
                }
                if (t0 <= t1) t = std::min(t, t0);
            }
            if (!std::isfinite(t) || t > 10.0) continue;
            const double z = t + (noise_m > 0 ? noise(rng) : 0.0);
            depth.at<std::uint16_t>(v, u) = cv::saturate_cast<std::uint16_t>(std::round(z / scale));
        }
    return depth;
}

}  // namespace monoscan::camera::test

namespace monoscan::camera::test {

/// A chessboard with cols x rows inner corners and `square_m` squares lying on the floor, its
/// first inner corner at floor point (x0, y0), its x axis turned by `yaw` from the robot's x
/// axis, rendered in grey (board black/white on a light grey floor) through the camera's full
/// model (edges subdivided, so lens distortion bends them) with 4x supersampling.
inline cv::Mat render_floor_board(const CameraModel& cam, int cols, int rows, double square_m,
                                  double x0, double y0, double yaw) {
    constexpr int kSuper = 4;
    cv::Mat big(cam.height * kSuper, cam.width * kSuper, CV_8UC1, cv::Scalar(170));
    const double c = std::cos(yaw), s = std::sin(yaw);
    auto floor_of = [&](double bx, double by) {
        return Eigen::Vector2d(x0 + c * bx - s * by, y0 + s * bx + c * by);
    };
    auto draw_quad = [&](double bx, double by, double size, int grey) {
        std::vector<cv::Point> poly;
        const double corners[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
        constexpr int kSteps = 8;
        for (int e = 0; e < 4; ++e)
            for (int k = 0; k < kSteps; ++k) {
                const double t = static_cast<double>(k) / kSteps;
                const double px = corners[e][0] + t * (corners[e + 1][0] - corners[e][0]);
                const double py = corners[e][1] + t * (corners[e + 1][1] - corners[e][1]);
                const Eigen::Vector2d f = floor_of(bx + px * size, by + py * size);
                const Eigen::Vector3d p_cam =
                    cam.T_robot_camera().inverse() * Eigen::Vector3d(f.x(), f.y(), 0.0);
                const auto pix = cam.project(p_cam);
                if (!pix) return;
                // Pixel centres at integers: the centre of big pixel (i) is at (i + 0.5)/k - 0.5.
                poly.emplace_back(
                    static_cast<int>(std::lround(((pix->x() + 0.5) * kSuper - 0.5) * 16)),
                    static_cast<int>(std::lround(((pix->y() + 0.5) * kSuper - 0.5) * 16)));
            }
        cv::fillPoly(big, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(grey), cv::LINE_8,
                     4);
    };
    // The squares, inside a white margin one square wide.
    for (int j = -2; j <= rows + 1; ++j)
        for (int i = -2; i <= cols + 1; ++i) {
            const bool border = i < -1 || j < -1 || i > cols - 1 || j > rows - 1;
            const bool black = !border && ((i + j) % 2 == 0);
            draw_quad(i * square_m, j * square_m, square_m, black ? 20 : 235);
        }
    cv::Mat out;
    cv::resize(big, out, {cam.width, cam.height}, 0, 0, cv::INTER_AREA);
    return out;
}

}  // namespace monoscan::camera::test
