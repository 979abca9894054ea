#include "selfsup/ground_labels.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/SVD>

namespace monoscan::selfsup {
namespace {

/// Floor points on z = slope_x * x from 0.5 to 4 m ahead, sparse lines every 0.2 m, plus a box
/// 0.3 m high at x in [2, 2.3], y in [-0.2, 0.2] (its front face and top).
std::vector<Eigen::Vector3f> scene_points(double slope_x = 0.0, double noise = 0.005) {
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0.0, noise);
    std::vector<Eigen::Vector3f> pts;
    for (double x = 0.5; x <= 4.0; x += 0.2)
        for (double y = -2.0; y <= 2.0; y += 0.02) {
            if (x >= 2.0 && x <= 2.3 && std::abs(y) <= 0.2) continue;
            pts.emplace_back(x, y, slope_x * x + n(rng));
        }
    for (double z = 0.0; z <= 0.3; z += 0.02)
        for (double y = -0.2; y <= 0.2; y += 0.02) pts.emplace_back(2.0, y, z + slope_x * 2.0);
    for (double x = 2.0; x <= 2.3; x += 0.02)
        for (double y = -0.2; y <= 0.2; y += 0.02) pts.emplace_back(x, y, 0.3 + slope_x * x);
    return pts;
}

std::uint8_t label_at(const GroundLabelling& g, double x, double y) {
    const int c = g.grid.cell_index(x, y);
    return c < 0 ? kCellUnknown : g.grid.label[static_cast<std::size_t>(c)];
}

TEST(GroundLabels, FloorObstacleUnknown) {
    const GroundLabelling g = label_ground(scene_points());
    ASSERT_TRUE(g.ok()) << g.reason;
    EXPECT_NEAR(g.normal.z(), 1.0, 1e-3);
    EXPECT_NEAR(g.offset_m, 0.0, 0.005);
    EXPECT_EQ(label_at(g, 1.12, 0.51), kCellTraversable);
    EXPECT_EQ(label_at(g, 2.12, 0.01), kCellObstacle);   // the box's top
    EXPECT_EQ(label_at(g, 2.01, -0.11), kCellObstacle);  // its front face
    EXPECT_EQ(label_at(g, 1.02, 0.01), kCellUnknown);    // between two lines: no points
    EXPECT_EQ(label_at(g, -1.0, 0.0), kCellUnknown);     // behind the robot
    // The box top is not reached by the growing, the floor beyond it is (around the box).
    EXPECT_FALSE(g.grid.grown[static_cast<std::size_t>(g.grid.cell_index(2.12, 0.01))]);
    EXPECT_TRUE(g.grid.grown[static_cast<std::size_t>(g.grid.cell_index(3.52, 0.01))]);
}

TEST(GroundLabels, PcaNormalMatchesLeastSquaresOnASlope) {
    const double slope = std::tan(4.0 * M_PI / 180.0);
    GroundLabelConfig cfg;
    cfg.similar_elevation_m = 0.05;
    const GroundLabelling g = label_ground(scene_points(slope), cfg);
    ASSERT_TRUE(g.ok()) << g.reason;
    // Reference: the plane z = a x + b y + c by SVD on the floor points.
    std::vector<Eigen::Vector3f> floor;
    for (const auto& p : scene_points(slope, 0.005))
        if (!(p.x() >= 1.99 && p.x() <= 2.31 && std::abs(p.y()) <= 0.21)) floor.push_back(p);
    Eigen::MatrixXd A(static_cast<Eigen::Index>(floor.size()), 3);
    Eigen::VectorXd b(static_cast<Eigen::Index>(floor.size()));
    for (std::size_t i = 0; i < floor.size(); ++i) {
        A.row(static_cast<Eigen::Index>(i)) << floor[i].x(), floor[i].y(), 1.0;
        b(static_cast<Eigen::Index>(i)) = floor[i].z();
    }
    const Eigen::Vector3d abc = A.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b);
    const Eigen::Vector3d ref = Eigen::Vector3d(-abc.x(), -abc.y(), 1.0).normalized();
    EXPECT_GT(g.normal.dot(ref), std::cos(0.3 * M_PI / 180.0));
    // The box is still an obstacle on the slope, the floor still floor.
    EXPECT_EQ(label_at(g, 2.12, 0.01), kCellObstacle);
    EXPECT_EQ(label_at(g, 3.72, -1.01), kCellTraversable);
}

TEST(GroundLabels, NoGroundInAPitOrBehindAWall) {
    std::vector<Eigen::Vector3f> pit;
    for (double x = 0.5; x < 3; x += 0.1)
        for (double y = -1; y < 1; y += 0.1) pit.emplace_back(x, y, -0.5);
    const GroundLabelling a = label_ground(pit);
    EXPECT_EQ(a.status, GroundStatus::kNoGround);
    EXPECT_NE(a.reason.find("pit"), std::string::npos);
    std::vector<Eigen::Vector3f> wall;
    for (double z = 0.1; z < 1.5; z += 0.02)
        for (double y = -1; y < 1; y += 0.02) wall.emplace_back(0.6, y, z);
    EXPECT_EQ(label_ground(wall).status, GroundStatus::kNoGround);
    EXPECT_EQ(label_ground({}).status, GroundStatus::kTooFewPoints);
}

TEST(GroundLabels, StepHeightDecides) {
    auto pts = scene_points();
    for (double y = 1.0; y < 1.2; y += 0.01) pts.emplace_back(3.01, y, 0.03f);  // a 3 cm ledge
    GroundLabelConfig low;
    low.step_height_m = 0.02;
    EXPECT_EQ(label_at(label_ground(pts, low), 3.01, 1.1), kCellObstacle);
    GroundLabelConfig high;
    high.step_height_m = 0.05;
    EXPECT_EQ(label_at(label_ground(pts, high), 3.01, 1.1), kCellTraversable);
}

TEST(GroundLabels, BadInput) {
    GroundLabelConfig cfg;
    cfg.cell_size_m = 0;
    EXPECT_THROW(label_ground({}, cfg), std::invalid_argument);
    std::vector<Eigen::Vector3f> nan{{NAN, 0, 0}};
    EXPECT_THROW(label_ground(nan), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::selfsup
