// Maier et al. IV-E: I_p through the floor homography into a bird's-eye local grid, into the
// occupancy grid, and A* on it; checked on a simulated frame against the world it shows.

#include "pipeline/birdseye_grid.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "../sim/test_world.hpp"
#include "camera/floor_projection.hpp"
#include "mapping/log_odds_update.hpp"
#include "pipeline/selfsup_online.hpp"
#include "planning/costmap.hpp"
#include "sim/renderer.hpp"

namespace monoscan::pipeline {
namespace {

struct Rendered {
    Pose2 pose{1.0, 2.5, 0.0};  // before frame: it is rendered from it
    sim::Renderer renderer;
    sim::RenderedFrame frame;
    Rendered()
        : renderer(sim::testing::small_room(), sim::testing::small_camera(), sim::RenderConfig{}),
          frame(renderer.render(pose, 0.0, 1)) {}
};

const Rendered& rendered() {
    static const Rendered r;
    return r;
}

FloorTruth world_truth(const sim::Scene& scene, const CameraModel& cam, const Pose2& pose,
                       const Eigen::Vector2d& p) {
    if (scene.in_collision(p, 0.0)) return FloorTruth::kOccupied;
    const Eigen::Vector2d c = pose * Eigen::Vector2d(cam.mounting.x_m, cam.mounting.y_m);
    if (scene.occluded({c.x(), c.y(), cam.mounting.height_m}, {p.x(), p.y(), 0.01}))
        return FloorTruth::kHidden;
    return FloorTruth::kFreeVisible;
}

TEST(BirdsEyeGrid, CellsAreTheBilinearSampleOfThePixelTheirFloorPointProjectsTo) {
    const CameraModel cam = sim::testing::small_camera();
    const BirdsEyeGrid bev(cam);
    cv::Mat ip(cam.height, cam.width, CV_32F);  // a smooth ramp: bilinear is exact on it
    for (int v = 0; v < ip.rows; ++v)
        for (int u = 0; u < ip.cols; ++u)
            ip.at<float>(v, u) = static_cast<float>(0.3 * u / cam.width + 0.5 * v / cam.height);
    const LocalTraversability local = bev.local(ip);
    const mapping::GridGeometry& g = local.geometry();
    int checked = 0;
    for (int y = 0; y < g.height(); y += 7)
        for (int x = 0; x < g.width(); x += 5) {
            const auto px = camera::floor_to_pixel(cam, g.center_of({x, y}));
            const float p = local.at({x, y});
            if (!px || px->x() < 1 || px->y() < 1 || px->x() > cam.width - 2 ||
                px->y() > cam.height - 2) {
                continue;
            }
            ASSERT_FALSE(std::isnan(p)) << x << "," << y;
            EXPECT_NEAR(p, 0.3 * px->x() / cam.width + 0.5 * px->y() / cam.height, 2e-3);
            ++checked;
        }
    EXPECT_GT(checked, 50);
    // Cells outside the view are unknown, and NaN pixels make their cells unknown.
    EXPECT_TRUE(std::isnan(local.at({0, 0})));
    cv::Mat unknown(cam.height, cam.width, CV_32F, cv::Scalar(std::nanf("")));
    const LocalTraversability none = bev.local(unknown);
    for (const float v : none.cells()) EXPECT_TRUE(std::isnan(v));
}

TEST(BirdsEyeGrid, TheTruthMasksLocalGridAgreesWithTheWorldWhereTheCameraSees) {
    const Rendered& r = rendered();
    const CameraModel& cam = r.renderer.camera();
    const LocalTraversability local = BirdsEyeGrid(cam).local(probability_from_mask(r.frame.mask));
    const GridAgreement a = local_grid_agreement(local, r.pose, [&](const Eigen::Vector2d& p) {
        return world_truth(r.renderer.scene(), cam, r.pose, p);
    });
    EXPECT_GT(a.free_seen, 500);
    EXPECT_GT(a.called_obstacle, 50);
    EXPECT_GE(a.free_rate(), 0.97) << a.free_called_free << " / " << a.free_seen;
    EXPECT_GE(a.obstacle_rate(), 0.9) << a.obstacle_consistent << " / " << a.called_obstacle;
    // An I_p that calls everything floor is caught: the box is not free.
    const cv::Mat all_floor(cam.height, cam.width, CV_32F, cv::Scalar(1.0f));
    const GridAgreement wrong = local_grid_agreement(
        BirdsEyeGrid(cam).local(all_floor), r.pose,
        [&](const Eigen::Vector2d& p) { return world_truth(r.renderer.scene(), cam, r.pose, p); });
    EXPECT_EQ(wrong.called_obstacle, 0);
    EXPECT_GT(wrong.free_seen, a.free_seen - 1);
}

TEST(BirdsEyeGrid, InsertedIntoTheOccupancyGridThePlanAheadGoesAroundTheBox) {
    const Rendered& r = rendered();
    const CameraModel& cam = r.renderer.camera();
    const BirdsEyeGrid bev(cam);
    mapping::MappingConfig mc;
    mapping::OccupancyGrid grid = mapping::make_occupancy_grid(mc);
    const LocalTraversability local = bev.local(probability_from_mask(r.frame.mask));
    for (int k = 0; k < 3; ++k) bev.insert(local, r.pose, mc, grid);  // three looks
    const auto state = [&](double x, double y) {
        return mapping::cell_state(grid.value_or_fill(grid.geometry().cell_of({x, y})), mc);
    };
    EXPECT_EQ(state(2.0, 2.5), mapping::CellState::kFree);       // floor in front
    EXPECT_EQ(state(2.75, 2.5), mapping::CellState::kOccupied);  // the box's front half
    EXPECT_EQ(state(0.5, 2.5), mapping::CellState::kUnknown);    // behind the robot
    planning::PlanningConfig pc;
    pc.unknown_is_obstacle = false;
    // Straight ahead the box and the floor it hides are obstacles: the farthest free cell
    // ahead lies in front of the box, beyond the robot's radius from it.
    const LocalPlan plan = plan_ahead(grid, mc, pc, r.pose, 3.5);
    ASSERT_TRUE(plan.has_goal);
    ASSERT_TRUE(plan.result.found()) << planning::to_string(plan.result.status);
    EXPECT_GT(plan.goal_m.x(), 2.0);
    EXPECT_LT(plan.goal_m.x(), 2.7 - pc.robot_radius_m + 0.05);
    EXPECT_NEAR(plan.result.length_m, plan.goal_m.x() - r.pose.x, 0.1);
    // A goal beside the box: A* on the distance-transform costmap goes around it.
    const planning::Costmap costmap = planning::make_costmap(grid, mc, pc);
    planning::GridPlanner planner(costmap, pc.inflation_cost);
    const planning::PlanResult around = planner.plan_world(plan.start_m, {3.0, 1.75});
    ASSERT_TRUE(around.found()) << planning::to_string(around.status);
    for (const auto& cell : around.cells) {
        const Eigen::Vector2d p = grid.geometry().center_of(cell);
        EXPECT_GT(r.renderer.scene().distance_to_obstacle(p), 0.15) << p.transpose();
    }
    EXPECT_THROW(plan_ahead(grid, mc, pc, r.pose, 0.0), std::invalid_argument);
}

TEST(BirdsEyeGrid, ConfigIsValidated) {
    BirdsEyeGridConfig c;
    c.x_max_m = c.x_min_m;
    EXPECT_THROW(c.validate(), std::invalid_argument);
    c = {};
    c.p_min = 0.5;
    EXPECT_THROW(c.validate(), std::invalid_argument);
    c = {};
    c.x_min_m = 50.0;
    c.x_max_m = 60.0;  // far beyond what the camera sees of the floor
    CameraModel cam = sim::testing::small_camera();
    cam.mounting.pitch_rad = -1.2;  // looking up: no floor
    EXPECT_THROW(BirdsEyeGrid(cam, c), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::pipeline
