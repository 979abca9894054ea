#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "camera/floor_projection.hpp"
#include "test_world.hpp"

namespace monoscan::sim {
namespace {

RenderConfig fast_config() {
    RenderConfig c;
    c.parallel = false;
    c.light_map_cell_m = 0.08;  // coarse enough for fast tests, fine enough for the shadow test
    return c;
}

class RendererTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        renderer_ = new Renderer(testing::small_room(), testing::small_camera(), fast_config());
    }
    static void TearDownTestSuite() {
        delete renderer_;
        renderer_ = nullptr;
    }
    static Renderer* renderer_;
};
Renderer* RendererTest::renderer_ = nullptr;

const Pose2 kPoses[] = {{1.0, 1.0, 0.3}, {1.5, 2.5, -0.2}, {5.0, 4.0, -2.5}, {2.0, 2.6, 1.5708}};

TEST_F(RendererTest, BoundaryMatchesCameraProjectionOfTheObstacleFoot) {
    // The renderer's ground truth agrees with CameraModel: the true foot points projected
    // through the camera fall on the rendered mask's floor/obstacle edge (row + 0.5).
    double sum = 0.0;
    int n = 0;
    for (const Pose2& pose : kPoses) {
        const RenderedFrame f = renderer_->render(pose, 0.0, 1);
        for (int u = 0; u < f.mask.width; ++u) {
            const Eigen::Vector2d& foot = f.foot_robot[static_cast<std::size_t>(u)];
            if (!foot.allFinite()) continue;
            const auto px = camera::floor_to_pixel(renderer_->camera(), foot);
            ASSERT_TRUE(px);
            // Silhouette columns (the foot projects into another column) are not edges of
            // the foot.
            if (std::abs(px->x() - u) > 0.5) continue;
            const double err =
                std::abs(px->y() - (f.boundary_row[static_cast<std::size_t>(u)] + 0.5));
            sum += err;
            ++n;
        }
    }
    ASSERT_GT(n, 300);
    EXPECT_LE(sum / n, 0.5);
    std::printf("foot projection vs mask edge: %.3f px mean over %d columns\n", sum / n, n);
}

TEST_F(RendererTest, InversePerspectiveOfTheBoundaryGivesTheTrueRange) {
    // A perfect boundary detector + pixel_to_floor at the boundary pixel's lower edge recovers
    // the true floor range to within the range spanned by one pixel row.
    int n = 0, within = 0;
    for (const Pose2& pose : kPoses) {
        const RenderedFrame f = renderer_->render(pose, 0.0, 1);
        for (int u = 0; u < f.mask.width; ++u) {
            const float range = f.floor_range_m[static_cast<std::size_t>(u)];
            const float row = f.boundary_row[static_cast<std::size_t>(u)];
            if (!std::isfinite(range) || !std::isfinite(row)) continue;
            const auto p = camera::pixel_to_floor(renderer_->camera(), {u, row + 0.5});
            const auto above = camera::pixel_to_floor(renderer_->camera(), {u, row - 0.5});
            const auto below = camera::pixel_to_floor(renderer_->camera(), {u, row + 1.5});
            ASSERT_TRUE(p && below);
            const double one_row = above ? above->norm() - below->norm() : 1.0;
            ++n;
            if (std::abs(p->norm() - range) <= 0.5 * one_row + 1e-3) ++within;
        }
    }
    ASSERT_GT(n, 300);
    EXPECT_GE(within, 0.95 * n);
}

TEST_F(RendererTest, FlagsTheColumnsWhoseFootIsAThinLeg) {
    // kPoses[0] looks straight at the test room's chair leg (2.4 cm, at 2.6, 1.5) with the big
    // cylinder and the walls beside it: a column is flagged exactly when its foot is on the leg.
    const RenderedFrame f = renderer_->render(kPoses[0], 0.0, 1);
    ASSERT_EQ(f.thin_leg.size(), static_cast<std::size_t>(f.mask.width));
    const Eigen::Vector2d leg(2.6, 1.5);
    int on_leg = 0, elsewhere = 0;
    for (int u = 0; u < f.mask.width; ++u) {
        const auto cu = static_cast<std::size_t>(u);
        const Eigen::Vector2d& foot = f.foot_robot[cu];
        if (!foot.allFinite()) {
            EXPECT_EQ(f.thin_leg[cu], 0) << "column " << u;
            continue;
        }
        const bool at_leg = ((kPoses[0] * foot) - leg).norm() < 0.012 + 1e-6;
        EXPECT_EQ(f.thin_leg[cu], at_leg ? 1 : 0) << "column " << u;
        (at_leg ? on_leg : elsewhere) += 1;
    }
    EXPECT_GE(on_leg, 1);
    EXPECT_GT(elsewhere, 50);
    EXPECT_TRUE(is_thin_leg(to_prism(Cylinder{{0, 0}, 0.015, 0.5, 0.0, 0})));
    EXPECT_FALSE(is_thin_leg(to_prism(Cylinder{{0, 0}, 0.016, 0.5, 0.0, 0})));
    EXPECT_FALSE(is_thin_leg(to_prism(Box{{0, 0}, {0.02, 0.02}, 0.0, 0.5, 0.0, 0})));
}

TEST_F(RendererTest, MaskAgreesWithAFullCastOfEveryPixel) {
    // The renderer takes the floor without a grid walk where nothing can stand in the way;
    // every pixel must still see what Scene::cast sees along the same ray.
    const CameraModel& cam = renderer_->camera();
    const Eigen::Isometry3d T_robot_camera = cam.T_robot_camera();
    for (const Pose2& pose : {kPoses[0], kPoses[2]}) {  // two views keep the test fast
        const RenderedFrame f = renderer_->render(pose, 0.0, 1);
        const Eigen::Vector2d cam_xy =
            pose * Eigen::Vector2d(T_robot_camera.translation().head<2>());
        const Eigen::Vector3d origin(cam_xy.x(), cam_xy.y(), T_robot_camera.translation().z());
        const double c = std::cos(pose.theta), s = std::sin(pose.theta);
        int floor = 0;
        for (int v = 0; v < cam.height; ++v)
            for (int u = 0; u < cam.width; ++u) {
                const Eigen::Vector3f r =
                    (T_robot_camera.linear() * cam.ray(Eigen::Vector2d(u, v))).cast<float>();
                const Eigen::Vector3d d(c * r.x() - s * r.y(), s * r.x() + c * r.y(), r.z());
                const Hit hit = renderer_->scene().cast(origin, d, 1e4);
                const std::uint8_t expected =
                    hit.surface == Surface::kFloor
                        ? Mask::kTraversable
                        : (hit.prism >= 0 ? Mask::kObstacle : Mask::kUnknown);
                ASSERT_EQ(f.mask.at(v, u), expected) << "pixel " << u << ", " << v;
                floor += expected == Mask::kTraversable ? 1 : 0;
            }
        EXPECT_GT(floor, cam.width * cam.height / 4);
    }
}

TEST_F(RendererTest, BoundaryIsTheFirstNonFloorPixelFromTheBottom) {
    const RenderedFrame f = renderer_->render(kPoses[0], 0.0, 1);
    for (int u = 0; u < f.mask.width; ++u) {
        const float row = f.boundary_row[static_cast<std::size_t>(u)];
        if (!std::isfinite(row)) continue;
        const int r = static_cast<int>(row);
        EXPECT_NE(f.mask.at(r, u), Mask::kTraversable);
        for (int v = r + 1; v < f.mask.height; ++v) EXPECT_EQ(f.mask.at(v, u), Mask::kTraversable);
    }
}

TEST_F(RendererTest, SameSeedSameBytesAnyThreads) {
    const RenderedFrame a = renderer_->render(kPoses[1], 0.4, 42);
    const RenderedFrame b = renderer_->render(kPoses[1], 0.4, 42);
    const Renderer parallel(testing::small_room(), testing::small_camera(), [] {
        RenderConfig c = fast_config();
        c.parallel = true;
        return c;
    }());
    const RenderedFrame c = parallel.render(kPoses[1], 0.4, 42);
    const RenderedFrame d = renderer_->render(kPoses[1], 0.4, 43);
    auto same = [](const cv::Mat& x, const cv::Mat& y) {
        return cv::norm(x, y, cv::NORM_INF) == 0;
    };
    EXPECT_TRUE(same(a.image, b.image));
    EXPECT_TRUE(same(a.image, c.image));
    EXPECT_TRUE(same(a.depth_mm, c.depth_mm));
    EXPECT_EQ(a.mask.data, c.mask.data);
    EXPECT_FALSE(same(a.image, d.image));  // noise follows the seed
    EXPECT_EQ(a.mask.data, d.mask.data);   // the truth does not
}

TEST_F(RendererTest, DepthIsCameraZOfTheFloor) {
    const RenderedFrame f = renderer_->render(kPoses[0], 0.0, 1);
    const CameraModel& cam = renderer_->camera();
    const Eigen::Isometry3d T_camera_robot = cam.T_robot_camera().inverse();
    int n = 0;
    for (int v = 0; v < f.mask.height; v += 3)
        for (int u = 0; u < f.mask.width; u += 3) {
            const std::uint16_t mm = f.depth_mm.at<std::uint16_t>(v, u);
            if (mm == 0 || f.mask.at(v, u) != Mask::kTraversable) continue;
            const auto p = camera::pixel_to_floor(cam, {u, v});
            ASSERT_TRUE(p);
            const double z = (T_camera_robot * Eigen::Vector3d(p->x(), p->y(), 0.0)).z();
            EXPECT_NEAR(mm * 0.001, z, 0.006 + 0.01 * z * z);
            EXPECT_GE(z, 0.49);
            ++n;
        }
    EXPECT_GT(n, 50);
}

TEST_F(RendererTest, LooksLikeACameraImage) {
    const RenderedFrame f = renderer_->render(kPoses[0], 0.0, 1);
    ASSERT_EQ(f.image.type(), CV_8UC3);
    cv::Mat gray;
    cv::cvtColor(f.image, gray, cv::COLOR_BGR2GRAY);
    const cv::Mat floor_mask(f.mask.height, f.mask.width, CV_8UC1,
                             const_cast<std::uint8_t*>(f.mask.data.data()));
    cv::Scalar mean, stddev;
    cv::meanStdDev(gray, mean, stddev, floor_mask == 255);
    EXPECT_GT(mean[0], 40.0);
    EXPECT_LT(mean[0], 210.0);
    EXPECT_GT(stddev[0], 3.0);  // texture + noise, no flat colours
    double lo = 0, hi = 0;
    cv::minMaxLoc(gray, &lo, &hi);
    EXPECT_LT(lo, hi - 40);
}

TEST_F(RendererTest, FloorUnderATableIsVisibleButNotTraversable) {
    const RenderedFrame f = renderer_->render(kPoses[3], 0.0, 1);
    int under = 0;
    for (std::size_t i = 0; i < f.mask.data.size(); ++i)
        if (f.mask.data[i] == Mask::kTraversable && f.footprint_mask.data[i] == Mask::kObstacle)
            ++under;
    EXPECT_GT(under, 20);
}

TEST_F(RendererTest, ShadowsDarkenTheFloorBehindObstacles) {
    // The floor at (3.45, 2.85) lies in the 0.5 m box's shadow from the light at (2, 2, 2.4);
    // the floor at (2.0, 1.0) sees both lights.
    RenderConfig no_shadows = fast_config();
    no_shadows.shadows = false;
    const Renderer flat(testing::small_room(), testing::small_camera(), no_shadows);
    EXPECT_NEAR(renderer_->floor_irradiance(2.0, 1.0).x(), flat.floor_irradiance(2.0, 1.0).x(),
                1e-4);
    EXPECT_LT(renderer_->floor_irradiance(3.45, 2.85).x(),
              flat.floor_irradiance(3.45, 2.85).x() - 0.15f);
}

/// The small room seen by a 160x120 omnidirectional camera (ring radii 8-56 px).
RenderConfig omni_config() {
    RenderConfig c = fast_config();
    OmniProjection o;
    o.inner_radius_px = 8.0;
    o.outer_radius_px = 56.0;
    c.omni = o;
    return c;
}

/// One omnidirectional renderer of the small room for the tests below (the bake is the slow
/// part under the sanitizers).
const Renderer& omni_renderer() {
    static const Renderer renderer(testing::small_room(), testing::small_camera(), omni_config());
    return renderer;
}

/// The mirror model written out: elevation linear in the radius.
double omni_elevation_rad(const OmniProjection& o, double radius_px) {
    const double frac = (radius_px - o.inner_radius_px) / (o.outer_radius_px - o.inner_radius_px);
    return (o.elevation_inner_deg + frac * (o.elevation_outer_deg - o.elevation_inner_deg)) * M_PI /
           180.0;
}

TEST(OmniRenderer, RingPixelsSeeAlongTheirBearingAndElevation) {
    const Renderer& renderer = omni_renderer();
    const auto ring = renderer.omni_ring();
    ASSERT_TRUE(ring);
    EXPECT_EQ(ring->columns, 160);
    const camera::OmniUnwarper panorama(*ring);
    const Pose2 pose(1.0, 1.0, 0.3);
    const RenderedFrame f = renderer.render(pose, 0.0, 1);
    // Outside the ring: black and unknown, and no depth anywhere.
    EXPECT_EQ(f.mask.at(0, 0), Mask::kUnknown);
    EXPECT_EQ(f.mask.at(60, 80 - 2), Mask::kUnknown);               // inside the inner radius
    EXPECT_LT(cv::mean(f.image(cv::Rect(0, 0, 20, 20)))[1], 25.0);  // sensor noise only
    EXPECT_EQ(cv::countNonZero(f.depth_mm), 0);
    // Each panorama column's truth: the obstacle foot lies along the column's bearing, and
    // the floor seen at the boundary's lower edge (elevation linear in the radius) is where
    // the foot is: ranges agree within the radial size of a pixel there.
    const OmniProjection& o = *renderer.config().omni;
    const double height = renderer.camera().mounting.height_m;
    int checked = 0;
    for (int u = 0; u < ring->columns; ++u) {
        const auto cu = static_cast<std::size_t>(u);
        const float range = f.floor_range_m[cu];
        if (!std::isfinite(range) || range > 3.0f) continue;
        const double bearing = panorama.bearing_of_column(u);
        const Eigen::Vector2d& foot = f.foot_robot[cu];
        EXPECT_NEAR(std::atan2(foot.y(), foot.x()), std::remainder(bearing, 2 * M_PI), 0.02)
            << "column " << u;
        auto floor_distance = [&](double row) {
            return height / std::tan(-omni_elevation_rad(o, panorama.radius_of_row(row)));
        };
        const double row = f.boundary_row[cu];
        const double near = floor_distance(row + 1.5), far = floor_distance(row - 0.5);
        EXPECT_GE(range, near) << "column " << u;
        EXPECT_LE(range, far) << "column " << u;
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

TEST(OmniRenderer, TruthBoundaryIsTheFirstNonFloorRingPointFromTheInside) {
    // Slow reference: cast every panorama sample's ray (no shortcut) from the inner radius out.
    const Renderer& renderer = omni_renderer();
    const auto ring = renderer.omni_ring();
    const camera::OmniUnwarper panorama(*ring);
    const OmniProjection& o = *renderer.config().omni;
    const Pose2 pose(5.0, 4.0, -2.5);
    const RenderedFrame f = renderer.render(pose, 0.0, 2);
    const Eigen::Vector3d origin(pose.x, pose.y, renderer.camera().mounting.height_m);
    int with_boundary = 0, agree_with_pixels = 0;
    for (int u = 0; u < ring->columns; ++u) {
        int first = -1;
        Surface first_surface = Surface::kNone;
        for (int r = panorama.size().height - 1; r >= 0 && first < 0; --r) {
            const double el = omni_elevation_rad(o, panorama.radius_of_row(r));
            const double az = panorama.bearing_of_column(u) + pose.theta;
            const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                    std::sin(el));
            first_surface = renderer.scene().cast(origin, d, 1e4).surface;
            if (first_surface != Surface::kFloor) first = r;
        }
        const float row = f.boundary_row[static_cast<std::size_t>(u)];
        const bool obstacle =
            first >= 0 && first_surface != Surface::kCeiling && first_surface != Surface::kNone;
        ASSERT_EQ(std::isfinite(row), obstacle) << "column " << u;
        if (!obstacle) continue;
        ASSERT_EQ(static_cast<int>(row), first) << "column " << u;
        ++with_boundary;
        // The rendered image's pixel nearest to the boundary sample shows an obstacle too,
        // except where the nearest pixel looks past a thin leg.
        const double theta = panorama.bearing_of_column(u), radius = panorama.radius_of_row(row);
        const int pv = static_cast<int>(std::lround(ring->centre_v_px - radius * std::sin(theta)));
        const int pu = static_cast<int>(std::lround(ring->centre_u_px + radius * std::cos(theta)));
        agree_with_pixels += f.mask.at(pv, pu) != Mask::kTraversable;
    }
    EXPECT_GT(with_boundary, 150);
    EXPECT_GT(agree_with_pixels, 0.8 * with_boundary);  // 87 % at this small ring
}

TEST(OmniRenderer, RejectsARingInsideOut) {
    RenderConfig c = omni_config();
    c.omni->outer_radius_px = c.omni->inner_radius_px;
    EXPECT_THROW(Renderer(testing::small_room(), testing::small_camera(), c),
                 std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::sim
