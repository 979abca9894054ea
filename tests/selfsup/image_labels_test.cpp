#include "selfsup/image_labels.hpp"

#include <gtest/gtest.h>

#include "../sim/test_world.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"
#include "sim/sensors.hpp"

namespace monoscan::selfsup {
namespace {

struct Agreement {
    double agree = 0;          ///< share of pixels labelled by both that agree
    double floor_covered = 0;  ///< share of true floor pixels labelled
    double obstacle_covered = 0;
};

Agreement compare(const Mask& labels, const Mask& truth) {
    long both = 0, same = 0, tf = 0, tfl = 0, to = 0, tol = 0;
    for (std::size_t i = 0; i < truth.data.size(); ++i) {
        const auto l = labels.data[i], t = truth.data[i];
        if (t == Mask::kTraversable) ++tf, tfl += l != Mask::kUnknown;
        if (t == Mask::kObstacle) ++to, tol += l != Mask::kUnknown;
        if (l == Mask::kUnknown || t == Mask::kUnknown) continue;
        ++both;
        same += l == t;
    }
    return {both ? double(same) / double(both) : 0.0, tf ? double(tfl) / double(tf) : 0.0,
            to ? double(tol) / double(to) : 0.0};
}

class ImageLabelsSim : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        sim::RenderConfig rc;
        rc.shadows = false;
        camera_ = sim::testing::small_camera();
        renderer_ = new sim::Renderer(sim::testing::small_room(), camera_, rc);
    }
    static void TearDownTestSuite() { delete renderer_; }
    static sim::Renderer* renderer_;
    static CameraModel camera_;
};
sim::Renderer* ImageLabelsSim::renderer_ = nullptr;
CameraModel ImageLabelsSim::camera_;

TEST_F(ImageLabelsSim, SweepLabelsAgreeWithTheSimulatorsMask) {
    const Pose2 pose(1.0, 1.0, 0.3);
    const sim::RenderedFrame frame = renderer_->render(pose, 0.0, 1);
    sim::Rng rng(7);
    const auto points = sim::simulate_sweep(renderer_->scene(), pose, sim::SweepConfig{}, rng);
    const ImageLabels l = labels_from_points(points, camera_);
    ASSERT_TRUE(l.ground.ok()) << l.ground.reason;
    EXPECT_NEAR(l.ground.normal.z(), 1.0, 1e-3);
    EXPECT_NEAR(l.ground.offset_m, 0.0, 0.01);
    const Agreement a = compare(l.mask, frame.mask);
    EXPECT_GT(a.agree, 0.95);
    EXPECT_GT(a.floor_covered, 0.5);
    EXPECT_GT(a.obstacle_covered, 0.3);
    const auto [t, o] = label_counts(l.mask);
    EXPECT_GT(t, 0);
    EXPECT_GT(o, 0);
}

TEST_F(ImageLabelsSim, DepthLabelsAgreeWithTheSimulatorsMask) {
    const Pose2 pose(1.0, 1.0, 0.3);
    const sim::RenderedFrame frame = renderer_->render(pose, 0.0, 1);
    const ImageLabels l = labels_from_depth(frame.depth_mm, 0.001, camera_);
    ASSERT_TRUE(l.ground.ok()) << l.ground.reason;
    const Agreement a = compare(l.mask, frame.mask);
    EXPECT_GT(a.agree, 0.97);
    EXPECT_GT(a.floor_covered, 0.6);
}

TEST_F(ImageLabelsSim, NoGroundLeavesEverythingUnknown) {
    std::vector<Eigen::Vector3f> wall;
    for (double z = 0.1; z < 1.5; z += 0.02)
        for (double y = -1; y < 1; y += 0.02)
            wall.emplace_back(0.6f, static_cast<float>(y), static_cast<float>(z));
    const ImageLabels l = labels_from_points(wall, camera_);
    EXPECT_FALSE(l.ground.ok());
    EXPECT_EQ(label_counts(l.mask), (std::pair<long, long>{0, 0}));
    EXPECT_THROW(labels_from_depth(cv::Mat(10, 10, CV_8UC1), 0.001, camera_),
                 std::invalid_argument);
}

TEST(ImageLabels, RayMarchMatchesAHandCase) {
    // A camera 0.5 m up looking level: the bottom row's centre ray meets the floor at
    // h / tan(angle below the axis); a floor cell there labels it, an obstacle cell in front
    // of it (taller than the ray at that distance) hides it.
    CameraModel cam;
    cam.width = 40;
    cam.height = 30;
    cam.fx = cam.fy = 20;
    cam.cx = 19.5;
    cam.cy = 14.5;
    cam.mounting.height_m = 0.5;
    std::vector<Eigen::Vector3f> floor;
    for (double x = 0.3; x < 6; x += 0.05)
        for (double y = -3; y < 3; y += 0.05) floor.emplace_back(x, y, 0.0f);
    ProjectionConfig pc;
    pc.fill_radius_cells = 0;
    const ImageLabels a = labels_from_points(floor, cam, {}, pc);
    ASSERT_TRUE(a.ground.ok());
    EXPECT_EQ(a.mask.at(29, 20), Mask::kTraversable);
    EXPECT_EQ(a.mask.at(5, 20), Mask::kUnknown);  // above the horizon
    auto with_box = floor;
    for (double y = -0.3; y < 0.3; y += 0.02)
        for (double z = 0; z < 0.4; z += 0.02)
            with_box.emplace_back(0.6f, static_cast<float>(y), static_cast<float>(z));
    const ImageLabels b = labels_from_points(with_box, cam, {}, pc);
    EXPECT_EQ(b.mask.at(29, 20), Mask::kObstacle);    // the ray meets the floor at ~0.7 m, behind
    EXPECT_EQ(b.mask.at(29, 0), Mask::kTraversable);  // the left edge passes beside the box
}

}  // namespace
}  // namespace monoscan::selfsup
