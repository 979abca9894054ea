#include "selfsup_grid.hpp"

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "io/atomic_file.hpp"
#include "io/map_render.hpp"
#include "io/map_server.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/world_yaml.hpp"
#include "planning/config.hpp"
#include "sim/scene.hpp"

namespace monoscan::cli {

namespace {
pipeline::BirdsEyeGridConfig view_to(double range_m) {
    pipeline::BirdsEyeGridConfig c;
    c.x_max_m = range_m;
    return c;
}
}  // namespace

SelfSupGridOutput::SelfSupGridOutput(const io::Dataset& dataset, const std::string& world,
                                     double range_m)
    : camera_(dataset.info.camera),
      birdseye_(dataset.info.camera, view_to(range_m)),
      grid_(mapping::make_occupancy_grid(mapping_)) {
    if (!world.empty()) scene_ = std::make_unique<sim::Scene>(io::load_world(world));
}

SelfSupGridOutput::~SelfSupGridOutput() = default;

void SelfSupGridOutput::add(const io::FrameRecord& frame, const cv::Mat& probability) {
    const std::optional<Pose2> pose = frame.gt_pose ? frame.gt_pose : frame.odom;
    if (!pose || probability.empty()) return;
    const pipeline::LocalTraversability local = birdseye_.local(probability);
    birdseye_.insert(local, *pose, mapping_, grid_);
    last_pose_ = pose;
    ++frames_;
    if (!scene_) return;
    // The world where the camera sees: free and visible, inside an obstacle, or hidden behind
    // one from the camera's centre.
    const CameraMounting& m = camera_.mounting;
    const Eigen::Vector2d c = *pose * Eigen::Vector2d(m.x_m, m.y_m);
    const Eigen::Vector3d eye(c.x(), c.y(), m.height_m);
    agreement_.add(pipeline::local_grid_agreement(local, *pose, [&](const Eigen::Vector2d& p) {
        if (scene_->in_collision(p, 0.0)) return pipeline::FloorTruth::kOccupied;
        if (scene_->occluded(eye, Eigen::Vector3d(p.x(), p.y(), 0.01)))
            return pipeline::FloorTruth::kHidden;
        return pipeline::FloorTruth::kFreeVisible;
    }));
}

nlohmann::json SelfSupGridOutput::write(const std::filesystem::path& out) const {
    nlohmann::json j{{"frames", frames_}};
    if (frames_ == 0) return j;
    io::write_map(out / "grid", io::to_map_server(grid_, mapping_));
    // IV-E: A* on the distance-transform costmap; a local planner may cross unknown cells.
    planning::PlanningConfig pc;
    pc.unknown_is_obstacle = false;
    const pipeline::LocalPlan plan =
        pipeline::plan_ahead(grid_, mapping_, pc, *last_pose_, birdseye_.config().x_max_m);
    const int scale = 4;
    cv::Mat picture = io::render_grid(grid_, scale);
    std::vector<Eigen::Vector2d> path;
    for (const auto& cell : plan.result.cells) path.push_back(grid_.geometry().center_of(cell));
    if (!path.empty()) io::draw_polyline(picture, grid_.geometry(), scale, path, {0, 160, 0}, 2);
    io::draw_pose(picture, grid_.geometry(), scale, *last_pose_, {200, 0, 0}, pc.robot_radius_m);
    io::write_image_atomic(out / "grid_plan.png", picture);
    j["plan"] = {{"status", plan.has_goal ? planning::to_string(plan.result.status) : "no goal"},
                 {"length_m", plan.result.length_m},
                 {"goal", {plan.goal_m.x(), plan.goal_m.y()}}};
    if (scene_) {
        const auto or_null = [](double v) {
            return std::isnan(v) ? nlohmann::json() : nlohmann::json(v);
        };
        j["agreement"] = {{"free_seen_cells", agreement_.free_seen},
                          {"free_called_free", or_null(agreement_.free_rate())},
                          {"called_obstacle_cells", agreement_.called_obstacle},
                          {"obstacle_consistent", or_null(agreement_.obstacle_rate())}};
    }
    return j;
}

}  // namespace monoscan::cli
