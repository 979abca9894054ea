#include "pipeline/birdseye_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "camera/floor_projection.hpp"
#include "planning/costmap.hpp"

namespace monoscan::pipeline {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}

void BirdsEyeGridConfig::validate() const {
    if (!(resolution_m > 0.001 && resolution_m <= 1.0))
        throw std::invalid_argument("resolution_m must be in (0.001, 1]");
    if (!(x_min_m >= 0.0 && x_max_m > x_min_m && x_max_m <= 100.0))
        throw std::invalid_argument("x_min_m, x_max_m must satisfy 0 <= x_min < x_max <= 100");
    if (!(half_width_m > 0.0 && half_width_m <= 100.0))
        throw std::invalid_argument("half_width_m must be in (0, 100]");
    if (!(p_min > 0.0 && p_min < 0.5)) throw std::invalid_argument("p_min must be in (0, 0.5)");
}

BirdsEyeGrid::BirdsEyeGrid(const CameraModel& camera, const BirdsEyeGridConfig& cfg) : cfg_(cfg) {
    cfg_.validate();
    const int w = static_cast<int>(std::ceil((cfg_.x_max_m - cfg_.x_min_m) / cfg_.resolution_m));
    const int h = static_cast<int>(std::ceil(2.0 * cfg_.half_width_m / cfg_.resolution_m));
    geometry_ = mapping::GridGeometry(cfg_.resolution_m, {cfg_.x_min_m, -cfg_.half_width_m}, w, h);
    // IV-E: the floor homography, cell by cell (row y of the maps = grid row y).
    map_u_.create(h, w, CV_32F);
    map_v_.create(h, w, CV_32F);
    int seen = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const auto px = camera::floor_to_pixel(camera, geometry_.center_of({x, y}));
            const bool in = px && camera.contains(*px);
            map_u_.at<float>(y, x) = in ? static_cast<float>((*px).x()) : -1.0f;
            map_v_.at<float>(y, x) = in ? static_cast<float>((*px).y()) : -1.0f;
            seen += in;
        }
    if (seen == 0) throw std::invalid_argument("bird's-eye grid: the camera sees none of it");
}

LocalTraversability BirdsEyeGrid::local(const cv::Mat& probability) const {
    if (probability.type() != CV_32FC1)
        throw std::invalid_argument("bird's-eye grid: I_p must be CV_32FC1");
    cv::Mat out;
    // Bilinear (the paper's interpolation); a tap on an unknown pixel or outside the image
    // makes the cell unknown (NaN propagates).
    cv::remap(probability, out, map_u_, map_v_, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar::all(kNaN));
    LocalTraversability local(geometry_, kNaN);
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x)
            if (map_u_.at<float>(y, x) >= 0.0f) local.at({x, y}) = out.at<float>(y, x);
    return local;
}

namespace {
// Bilinear read of the local grid at a robot-frame point; NaN when a tap is unknown.
float sample(const LocalTraversability& local, const Eigen::Vector2d& p) {
    const mapping::GridGeometry& g = local.geometry();
    const double fx = (p.x() - g.origin().x()) / g.resolution() - 0.5;
    const double fy = (p.y() - g.origin().y()) / g.resolution() - 0.5;
    const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
    const double ax = fx - x0, ay = fy - y0;
    const float v00 = local.value_or_fill({x0, y0}), v10 = local.value_or_fill({x0 + 1, y0});
    const float v01 = local.value_or_fill({x0, y0 + 1}),
                v11 = local.value_or_fill({x0 + 1, y0 + 1});
    return static_cast<float>((1 - ay) * ((1 - ax) * v00 + ax * v10) +
                              ay * ((1 - ax) * v01 + ax * v11));
}
}  // namespace

void BirdsEyeGrid::insert(const LocalTraversability& local, const Pose2& T_world_robot,
                          const mapping::MappingConfig& mapping,
                          mapping::OccupancyGrid& grid) const {
    if (std::abs(grid.geometry().resolution() - cfg_.resolution_m) > 1e-9 &&
        grid.geometry().cell_count() > 0)
        throw std::invalid_argument("bird's-eye grid: the occupancy grid's resolution differs");
    // The view's footprint in the world, and the world cells inside it.
    Eigen::Vector2d lo(std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const double x : {cfg_.x_min_m, cfg_.x_max_m})
        for (const double y : {-cfg_.half_width_m, cfg_.half_width_m}) {
            const Eigen::Vector2d w = T_world_robot * Eigen::Vector2d(x, y);
            lo = lo.cwiseMin(w);
            hi = hi.cwiseMax(w);
        }
    grid.grow_to_include(lo, hi, mapping.growth_margin_cells);
    const mapping::GridGeometry& g = grid.geometry();
    const mapping::CellIndex a = g.cell_of(lo), b = g.cell_of(hi);
    const Pose2 T_robot_world = T_world_robot.inverse();
    const double p_max = 1.0 - cfg_.p_min;
    for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) {
            const float p = sample(local, T_robot_world * g.center_of({x, y}));
            if (std::isnan(p)) continue;
            // Occupancy evidence of "obstacle" = 1 - P(traversable).
            const double occ = std::clamp(1.0 - static_cast<double>(p), cfg_.p_min, p_max);
            float& cell = grid.at({x, y});
            cell = static_cast<float>(std::clamp(cell + std::log(occ / (1.0 - occ)),
                                                 mapping.log_odds_min, mapping.log_odds_max));
            if (cell == 0.0f) cell = 1e-6f;  // observed: never the "unknown" 0
        }
}

double GridAgreement::free_rate() const {
    return free_seen ? static_cast<double>(free_called_free) / static_cast<double>(free_seen)
                     : std::numeric_limits<double>::quiet_NaN();
}
double GridAgreement::obstacle_rate() const {
    return called_obstacle
               ? static_cast<double>(obstacle_consistent) / static_cast<double>(called_obstacle)
               : std::numeric_limits<double>::quiet_NaN();
}
void GridAgreement::add(const GridAgreement& o) {
    free_seen += o.free_seen;
    free_called_free += o.free_called_free;
    called_obstacle += o.called_obstacle;
    obstacle_consistent += o.obstacle_consistent;
}

GridAgreement local_grid_agreement(const LocalTraversability& local, const Pose2& T_world_robot,
                                   const std::function<FloorTruth(const Eigen::Vector2d&)>& truth) {
    GridAgreement a;
    const mapping::GridGeometry& g = local.geometry();
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
            const float p = local.at({x, y});
            if (std::isnan(p)) continue;
            const FloorTruth t = truth(T_world_robot * g.center_of({x, y}));
            if (t == FloorTruth::kFreeVisible) {
                ++a.free_seen;
                a.free_called_free += p >= 0.5f;
            }
            if (p < 0.5f) {
                ++a.called_obstacle;
                a.obstacle_consistent += t != FloorTruth::kFreeVisible;
            }
        }
    return a;
}

LocalPlan plan_ahead(const mapping::OccupancyGrid& grid, const mapping::MappingConfig& mapping,
                     const planning::PlanningConfig& planning, const Pose2& T_world_robot,
                     double lookahead_m) {
    if (!(lookahead_m > 0.0)) throw std::invalid_argument("lookahead_m must be > 0");
    const planning::Costmap costmap = planning::make_costmap(grid, mapping, planning);
    LocalPlan plan;
    plan.start_m = T_world_robot * Eigen::Vector2d(0, 0);
    const double step = grid.geometry().resolution();
    for (double d = lookahead_m; d > step; d -= step) {
        const Eigen::Vector2d goal = T_world_robot * Eigen::Vector2d(d, 0);
        if (costmap.traversable(costmap.geometry.cell_of(goal))) {
            plan.goal_m = goal;
            plan.has_goal = true;
            break;
        }
    }
    if (!plan.has_goal) return plan;
    planning::GridPlanner planner(costmap, planning.inflation_cost);
    plan.result = planner.plan_world(plan.start_m, plan.goal_m);
    return plan;
}

}  // namespace monoscan::pipeline
