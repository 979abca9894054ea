#include "io/map_render.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace monoscan::io {

cv::Mat render_grid(const mapping::OccupancyGrid& grid, int scale) {
    const mapping::GridGeometry& g = grid.geometry();
    cv::Mat gray(std::max(g.height(), 1), std::max(g.width(), 1), CV_8UC1, cv::Scalar(205));
    for (int y = 0; y < g.height(); ++y) {
        auto* row = gray.ptr<std::uint8_t>(g.height() - 1 - y);
        for (int x = 0; x < g.width(); ++x) {
            const float l = grid.at({x, y});
            if (l == 0.0f) continue;  // unknown: map_server grey
            const double p = mapping::probability_from_log_odds(l);
            row[x] = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - p)));
        }
    }
    cv::Mat bgr;
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    if (scale > 1) cv::resize(bgr, bgr, cv::Size(), scale, scale, cv::INTER_NEAREST);
    return bgr;
}

cv::Point2d to_pixel(const mapping::GridGeometry& g, int scale, const Eigen::Vector2d& p) {
    const double cx = (p.x() - g.origin().x()) / g.resolution();
    const double cy = (p.y() - g.origin().y()) / g.resolution();
    return {cx * scale, (g.height() - cy) * scale};
}

void draw_polyline(cv::Mat& image, const mapping::GridGeometry& g, int scale,
                   const std::vector<Eigen::Vector2d>& points, const cv::Scalar& bgr,
                   int thickness) {
    for (std::size_t i = 1; i < points.size(); ++i)
        cv::line(image, to_pixel(g, scale, points[i - 1]), to_pixel(g, scale, points[i]), bgr,
                 thickness, cv::LINE_AA);
}

void draw_particles(cv::Mat& image, const mapping::GridGeometry& g, int scale,
                    const std::vector<Pose2>& poses, const std::vector<double>& weights) {
    double lo = INFINITY, hi = -INFINITY;
    for (double w : weights) {
        lo = std::min(lo, w);
        hi = std::max(hi, w);
    }
    const double tick_m = 4.0 * g.resolution();
    // Least likely first, so the likeliest are drawn on top.
    std::vector<std::size_t> order(poses.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (weights.size() == poses.size())
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return weights[a] < weights[b]; });
    for (std::size_t i : order) {
        const double t =
            weights.size() == poses.size() && hi > lo ? (weights[i] - lo) / (hi - lo) : 1.0;
        const cv::Scalar color(0, 255.0 * t, 255.0 * (1.0 - t));
        const Pose2& p = poses[i];
        const Eigen::Vector2d a(p.x, p.y);
        const Eigen::Vector2d b =
            a + tick_m * Eigen::Vector2d(std::cos(p.theta), std::sin(p.theta));
        cv::line(image, to_pixel(g, scale, a), to_pixel(g, scale, b), color, 1, cv::LINE_AA);
        cv::circle(image, to_pixel(g, scale, a), 2, color, cv::FILLED);  // visible at 1 px per cell
    }
}

void draw_pose(cv::Mat& image, const mapping::GridGeometry& g, int scale, const Pose2& pose,
               const cv::Scalar& bgr, double radius_m) {
    const Eigen::Vector2d c(pose.x, pose.y);
    const int r = std::max(2, static_cast<int>(std::lround(radius_m / g.resolution() * scale)));
    cv::circle(image, to_pixel(g, scale, c), r, bgr, 1, cv::LINE_AA);
    const Eigen::Vector2d h =
        c + 2.0 * radius_m * Eigen::Vector2d(std::cos(pose.theta), std::sin(pose.theta));
    cv::line(image, to_pixel(g, scale, c), to_pixel(g, scale, h), bgr, 1, cv::LINE_AA);
}

}  // namespace monoscan::io
