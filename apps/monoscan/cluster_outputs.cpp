#include "cluster_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "mapping/grid_geometry.hpp"

namespace monoscan::cli {

cv::Mat pixel_ids(const cv::Mat& labels, int cell_px, const cv::Rect& fov, cv::Size size) {
    cv::Mat ids(size, CV_32SC1, cv::Scalar(-1));
    const cv::Rect crop = fov.empty() ? cv::Rect(0, 0, size.width, size.height) : fov;
    for (int r = 0; r < labels.rows; ++r)
        for (int c = 0; c < labels.cols; ++c)
            ids(cv::Rect(crop.x + c * cell_px, crop.y + r * cell_px, cell_px, cell_px) &
                cv::Rect(0, 0, size.width, size.height))
                .setTo(labels.at<std::int32_t>(r, c));
    return ids;
}

namespace {

cv::Vec3b colour_of(int id) {
    if (id < 0) return {0, 0, 0};
    // Golden-angle hues, three brightness levels: neighbouring ids look different.
    const double hue = std::fmod(id * 137.508, 360.0);
    const double value = 1.0 - 0.25 * ((id / 7) % 3);
    cv::Mat hsv(1, 1, CV_32FC3, cv::Scalar(hue, 0.85, value)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3f f = bgr.at<cv::Vec3f>(0, 0);
    return {cv::saturate_cast<std::uint8_t>(f[0] * 255),
            cv::saturate_cast<std::uint8_t>(f[1] * 255),
            cv::saturate_cast<std::uint8_t>(f[2] * 255)};
}

}  // namespace

cv::Mat cluster_picture(const cv::Mat& ids) {
    cv::Mat out(ids.size(), CV_8UC3);
    std::map<int, cv::Vec3b> cache;
    for (int y = 0; y < ids.rows; ++y)
        for (int x = 0; x < ids.cols; ++x) {
            const int id = ids.at<std::int32_t>(y, x);
            auto it = cache.find(id);
            if (it == cache.end()) it = cache.emplace(id, colour_of(id)).first;
            out.at<cv::Vec3b>(y, x) = it->second;
        }
    return out;
}

cv::Mat cluster_figure(const std::vector<cv::Mat>& images, const std::vector<cv::Mat>& pictures) {
    if (images.empty() || images.size() != pictures.size())
        throw std::invalid_argument("cluster_figure: one picture per image expected");
    std::vector<cv::Mat> columns;
    for (std::size_t i = 0; i < images.size(); ++i) {
        // Half size: the figure goes into docs; cluster colours stay unblended.
        cv::Mat image, picture, column;
        cv::resize(images[i], image, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
        cv::resize(pictures[i], picture, image.size(), 0.0, 0.0, cv::INTER_NEAREST);
        cv::vconcat(image, picture, column);
        columns.push_back(column);
        if (i + 1 < images.size())
            columns.emplace_back(column.rows, 2, CV_8UC3, cv::Scalar::all(255));
    }
    cv::Mat figure;
    cv::hconcat(columns, figure);
    return figure;
}

void ClusterMapper::add(const cv::Mat& depth_mm, const cv::Mat& ids, const CameraModel& camera,
                        const Pose2& T_world_robot, int stride_px) {
    const Eigen::Isometry3d T_robot_camera = camera.T_robot_camera();
    for (int v = 0; v < depth_mm.rows; v += stride_px)
        for (int u = 0; u < depth_mm.cols; u += stride_px) {
            const std::uint16_t d = depth_mm.at<std::uint16_t>(v, u);
            const int id = ids.at<std::int32_t>(v, u);
            if (d == 0 || id < 0) continue;
            const Eigen::Vector3d p_robot = T_robot_camera * (camera.ray({u, v}) * (d * 1e-3));
            const Eigen::Vector2d p_world = T_world_robot * Eigen::Vector2d(p_robot.head<2>());
            const std::pair<int, int> cell{
                static_cast<int>(std::floor(p_world.x() / resolution_m_)),
                static_cast<int>(std::floor(p_world.y() / resolution_m_))};
            ++votes_[cell][id];
        }
}

mapping::Grid<int> ClusterMapper::id_grid() const {
    if (votes_.empty()) return {};
    int x0 = votes_.begin()->first.first, x1 = x0, y0 = votes_.begin()->first.second, y1 = y0;
    for (const auto& [cell, ids] : votes_) {
        x0 = std::min(x0, cell.first);
        x1 = std::max(x1, cell.first);
        y0 = std::min(y0, cell.second);
        y1 = std::max(y1, cell.second);
    }
    const mapping::GridGeometry geometry(resolution_m_,
                                         Eigen::Vector2d(x0 * resolution_m_, y0 * resolution_m_),
                                         x1 - x0 + 1, y1 - y0 + 1);
    mapping::Grid<int> grid(geometry, -1);
    for (const auto& [cell, ids] : votes_) {
        int best = -1, count = 0;
        for (const auto& [id, n] : ids)
            if (n > count) {
                best = id;
                count = n;
            }
        grid.at({cell.first - x0, cell.second - y0}) = best;
    }
    return grid;
}

mapping::OccupancyGrid ClusterMapper::occupancy(const mapping::Grid<int>& ids,
                                                const cluster::ClusterLookup& lookup) const {
    mapping::OccupancyGrid grid(ids.geometry(), 0.0f);
    const float occupied = mapping::log_odds_from_probability(0.95);
    const float free = mapping::log_odds_from_probability(0.05);
    for (std::size_t i = 0; i < ids.cells().size(); ++i) {
        const int id = ids.cells()[i];
        if (id < 0) continue;
        const cluster::Terrain t = lookup.at(id);
        grid.cells()[i] = t == cluster::Terrain::kObstacle   ? occupied
                          : t == cluster::Terrain::kDrivable ? free
                                                             : 0.0f;
    }
    return grid;
}

cv::Mat id_grid_picture(const mapping::Grid<int>& ids) {
    const mapping::GridGeometry& g = ids.geometry();
    cv::Mat m(g.height(), g.width(), CV_32SC1);
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x)
            m.at<std::int32_t>(g.height() - 1 - y, x) = ids.at({x, y});
    return cluster_picture(m);
}

}  // namespace monoscan::cli
