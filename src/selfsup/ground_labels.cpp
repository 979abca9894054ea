#include "selfsup/ground_labels.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

namespace monoscan::selfsup {

void GroundLabelConfig::validate() const {
    if (!(cell_size_m > 0.0 && cell_size_m <= 1.0))
        throw std::invalid_argument("cell_size_m must be in (0, 1] m");
    if (!(max_range_m > cell_size_m && max_range_m <= 100.0))
        throw std::invalid_argument("max_range_m must be in (cell_size_m, 100] m");
    if (!(similar_elevation_m > 0.0))
        throw std::invalid_argument("similar_elevation_m must be > 0");
    if (grow_radius_cells < 1 || grow_radius_cells > 50)
        throw std::invalid_argument("grow_radius_cells must be in [1, 50]");
    if (!(step_height_m > 0.0)) throw std::invalid_argument("step_height_m must be > 0");
    if (!(seed_radius_m > 0.0)) throw std::invalid_argument("seed_radius_m must be > 0");
    if (!(seed_elevation_m > 0.0)) throw std::invalid_argument("seed_elevation_m must be > 0");
    if (min_ground_points < 3) throw std::invalid_argument("min_ground_points must be >= 3");
    if (!(max_plane_tilt_deg > 0.0 && max_plane_tilt_deg < 90.0))
        throw std::invalid_argument("max_plane_tilt_deg must be in (0, 90)");
}

int GroundGrid::cell_index(double x_m, double y_m) const {
    const double cx = std::floor((x_m - origin_x_m) / cell_size_m);
    const double cy = std::floor((y_m - origin_y_m) / cell_size_m);
    if (!(cx >= 0 && cy >= 0 && cx < cols && cy < rows)) return -1;
    return static_cast<int>(cy) * cols + static_cast<int>(cx);
}

GroundLabelling label_ground(const std::vector<Eigen::Vector3f>& points_robot,
                             const GroundLabelConfig& cfg) {
    cfg.validate();
    GroundLabelling out;
    GroundGrid& g = out.grid;
    g.cell_size_m = cfg.cell_size_m;
    const int half = static_cast<int>(std::ceil(cfg.max_range_m / cfg.cell_size_m));
    g.cols = g.rows = 2 * half;
    g.origin_x_m = g.origin_y_m = -half * cfg.cell_size_m;
    const auto cells = static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows);
    g.label.assign(cells, kCellUnknown);
    g.top_m.assign(cells, std::numeric_limits<float>::quiet_NaN());
    g.grown.assign(cells, 0);

    // Maier et al. IV-A: end points into the xy grid, mean elevation per cell.
    std::vector<int> point_cell(points_robot.size(), -1);
    std::vector<double> sum_z(cells, 0.0);
    std::vector<float> zlo(cells, std::numeric_limits<float>::infinity());
    std::vector<float> zhi(cells, -std::numeric_limits<float>::infinity());
    std::vector<int> count(cells, 0);
    for (std::size_t i = 0; i < points_robot.size(); ++i) {
        const Eigen::Vector3f& p = points_robot[i];
        if (!p.allFinite()) throw std::invalid_argument("label_ground: a point is not finite");
        if (std::hypot(p.x(), p.y()) > cfg.max_range_m) continue;
        const int c = g.cell_index(p.x(), p.y());
        if (c < 0) continue;
        point_cell[i] = c;
        const auto uc = static_cast<std::size_t>(c);
        sum_z[uc] += p.z();
        zlo[uc] = std::min(zlo[uc], p.z());
        zhi[uc] = std::max(zhi[uc], p.z());
        ++count[uc];
    }
    auto mean_z = [&](int c) {
        return sum_z[static_cast<std::size_t>(c)] / count[static_cast<std::size_t>(c)];
    };

    // Seed: the robot stands on the ground (z = 0 in its frame), but its own cell is not
    // observed, so the nearest observed flat cell within the seed radius at floor level is used.
    int seed = -1;
    double best = cfg.seed_radius_m;
    int observed = 0;
    for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.cols; ++c) {
            const int k = r * g.cols + c;
            if (count[static_cast<std::size_t>(k)] == 0) continue;
            ++observed;
            const double x = g.origin_x_m + (c + 0.5) * g.cell_size_m;
            const double y = g.origin_y_m + (r + 0.5) * g.cell_size_m;
            const double d = std::hypot(x, y);
            // A floor cell is flat: its points span no more than the step height.
            const bool flat = zhi[static_cast<std::size_t>(k)] - zlo[static_cast<std::size_t>(k)] <=
                              cfg.step_height_m;
            if (d < best && flat && std::abs(mean_z(k)) <= cfg.seed_elevation_m) {
                best = d;
                seed = k;
            }
        }
    if (observed == 0) {
        out.status = GroundStatus::kTooFewPoints;
        out.reason = "no range points within " + std::to_string(cfg.max_range_m) + " m";
        return out;
    }
    if (seed < 0) {
        out.status = GroundStatus::kNoGround;
        out.reason = "no floor-level cell within " + std::to_string(cfg.seed_radius_m) +
                     " m of the robot (a wall in front, or the robot in a pit)";
        return out;
    }

    // Region growing over cells of similar mean elevation (breadth first).
    std::deque<int> queue{seed};
    g.grown[static_cast<std::size_t>(seed)] = 1;
    const int R = cfg.grow_radius_cells;
    while (!queue.empty()) {
        const int k = queue.front();
        queue.pop_front();
        const int r0 = k / g.cols, c0 = k % g.cols;
        const double z0 = mean_z(k);
        for (int dr = -R; dr <= R; ++dr)
            for (int dc = -R; dc <= R; ++dc) {
                const int r = r0 + dr, c = c0 + dc;
                if (r < 0 || c < 0 || r >= g.rows || c >= g.cols) continue;
                const int n = r * g.cols + c;
                const auto un = static_cast<std::size_t>(n);
                if (g.grown[un] || count[un] == 0) continue;
                if (std::abs(mean_z(n) - z0) >= cfg.similar_elevation_m) continue;
                g.grown[un] = 1;
                queue.push_back(n);
            }
    }

    // PCA of the grown cells' points: the normal is the eigenvector of the smallest eigenvalue.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t i = 0; i < points_robot.size(); ++i)
        if (point_cell[i] >= 0 && g.grown[static_cast<std::size_t>(point_cell[i])]) {
            mean += points_robot[i].cast<double>();
            ++n;
        }
    out.ground_points = n;
    if (n < cfg.min_ground_points) {
        out.status = GroundStatus::kTooFewPoints;
        out.reason = "the ground region holds " + std::to_string(n) + " points, fewer than " +
                     std::to_string(cfg.min_ground_points);
        return out;
    }
    mean /= n;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < points_robot.size(); ++i)
        if (point_cell[i] >= 0 && g.grown[static_cast<std::size_t>(point_cell[i])]) {
            const Eigen::Vector3d d = points_robot[i].cast<double>() - mean;
            cov += d * d.transpose();
        }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3d normal = eig.eigenvectors().col(0);  // eigenvalues ascend
    if (normal.z() < 0) normal = -normal;
    const double tilt_deg = std::acos(std::clamp(normal.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
    if (tilt_deg > cfg.max_plane_tilt_deg) {
        out.status = GroundStatus::kNoGround;
        out.reason = "the grown region is tilted " + std::to_string(tilt_deg) +
                     " deg from level (more than max_plane_tilt_deg): not a floor";
        return out;
    }
    out.normal = normal;
    out.offset_m = -normal.dot(mean);

    // Every cell with points, grown or not, by its deviation from the plane.
    std::vector<float> low(cells, std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < points_robot.size(); ++i) {
        if (point_cell[i] < 0) continue;
        const auto c = static_cast<std::size_t>(point_cell[i]);
        const auto h = static_cast<float>(out.height_above(points_robot[i].cast<double>()));
        if (!(g.top_m[c] >= h)) g.top_m[c] = h;
        low[c] = std::min(low[c], h);
    }
    for (std::size_t c = 0; c < cells; ++c) {
        if (count[c] == 0) continue;
        const bool step = g.top_m[c] > cfg.step_height_m || low[c] < -cfg.step_height_m;
        g.label[c] = step ? kCellObstacle : kCellTraversable;
    }
    out.status = GroundStatus::kOk;
    return out;
}

}  // namespace monoscan::selfsup
