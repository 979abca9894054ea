#pragma once
// A synthetic camera frame of a convex room for the flood-fill and wall tests: the floor
// (textured with noise) and walls given as half-planes of the robot frame, rendered through the
// project's camera model, so every floor pixel, the boundary per column and each wall's line on
// the floor are known.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "camera/floor_projection.hpp"
#include "core/camera_model.hpp"

namespace monoscan::testing {

/// 60 degree horizontal field of view, 0.3 m high, pitched down 15 degrees, no distortion.
inline CameraModel room_camera(int width = 320, int height = 240) {
    CameraModel c;
    c.width = width;
    c.height = height;
    c.fx = c.fy = width / (2.0 * std::tan(30.0 * std::numbers::pi / 180.0));
    c.cx = (width - 1) / 2.0;
    c.cy = (height - 1) / 2.0;
    c.mounting.height_m = 0.3;
    c.mounting.pitch_rad = 15.0 * std::numbers::pi / 180.0;
    return c;
}

/// Floor is where normal . p < offset (robot frame, metres) for every wall.
struct RoomWall {
    Eigen::Vector2d normal;
    double offset = 0;
    cv::Vec3b colour{170, 180, 190};
};

struct RoomFrame {
    cv::Mat bgr;
    cv::Mat floor;                ///< CV_8UC1, 255 where the pixel sees the floor
    std::vector<float> boundary;  ///< first non-floor row going up per column (NaN: none)
};

/// `noise` is the uniform texture amplitude of the floor (8-bit levels); `scale` multiplies
/// every colour (a dark frame).
inline RoomFrame render_room(const CameraModel& cam, const std::vector<RoomWall>& walls,
                             cv::Vec3b floor_colour, int noise, unsigned seed, double scale = 1.0) {
    RoomFrame f;
    f.bgr.create(cam.height, cam.width, CV_8UC3);
    f.floor.create(cam.height, cam.width, CV_8UC1);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> tex(-noise, noise), small(-2, 2);
    const auto c8 = [scale](double v) {
        return static_cast<std::uint8_t>(std::clamp(std::lround(v * scale), 0L, 255L));
    };
    const Eigen::Matrix3d R = cam.T_robot_camera().rotation();
    for (int r = 0; r < cam.height; ++r)
        for (int c = 0; c < cam.width; ++c) {
            const auto p = camera::pixel_to_floor(cam, {c, r});
            const Eigen::Vector3d ray = R * cam.ray({c, r});
            const Eigen::Vector2d dir(ray.x(), ray.y());
            // The wall the ray meets first in the floor plane.
            double best = std::numeric_limits<double>::infinity();
            const RoomWall* hit = nullptr;
            for (const RoomWall& w : walls) {
                const double along = w.normal.dot(dir);
                if (along <= 0) continue;
                const double t = w.offset / along;
                if (t < best) best = t, hit = &w;
            }
            bool is_floor = p.has_value();
            if (p)
                for (const RoomWall& w : walls) is_floor = is_floor && w.normal.dot(*p) < w.offset;
            f.floor.at<std::uint8_t>(r, c) = is_floor ? 255 : 0;
            cv::Vec3b& px = f.bgr.at<cv::Vec3b>(r, c);
            if (is_floor) {
                const int n = tex(rng);
                px = {c8(floor_colour[0] + n), c8(floor_colour[1] + n + small(rng)),
                      c8(floor_colour[2] + n)};
            } else {
                const cv::Vec3b w = hit ? hit->colour : cv::Vec3b(200, 200, 200);
                const int n = small(rng);
                px = {c8(w[0] + n), c8(w[1] + n), c8(w[2] + n)};
            }
        }
    f.boundary.assign(static_cast<std::size_t>(cam.width), std::numeric_limits<float>::quiet_NaN());
    for (int c = 0; c < cam.width; ++c)
        for (int r = cam.height - 1; r >= 0; --r)
            if (f.floor.at<std::uint8_t>(r, c) != 255) {
                f.boundary[c] = static_cast<float>(r);
                break;
            }
    return f;
}

/// A wall facing the robot at distance d ahead, turned by yaw (radians) about the vertical.
inline RoomWall wall_ahead(double d, double yaw = 0.0, cv::Vec3b colour = {170, 180, 190}) {
    return {Eigen::Vector2d(std::cos(yaw), std::sin(yaw)), d, colour};
}

}  // namespace monoscan::testing
