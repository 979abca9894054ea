#include "sim/scene.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "io/world_yaml.hpp"
#include "sim/random.hpp"
#include "test_world.hpp"

namespace monoscan::sim {
namespace {

/// Slow reference: march along the ray in 4 mm steps (thinner than every shape of the test
/// room: the 24 mm leg, the 30 mm table top) to the first point inside a prism or below the
/// floor, then again in 0.25 mm steps over the last coarse step.
double dense_first_hit(const Scene& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                       double t_max) {
    auto solid = [&](double t) {
        const Eigen::Vector3d p = o + t * d;
        if (p.z() <= 0.0) return true;
        if (scene.world().ceiling_height_m && p.z() >= *scene.world().ceiling_height_m) return true;
        for (const Prism& prism : scene.prisms())
            if (p.z() >= prism.z_min && p.z() <= prism.z_max &&
                prism_distance(prism, p.head<2>()) <= 0.0)
                return true;
        return false;
    };
    const double coarse = 0.004 / d.norm(), fine = 0.00025 / d.norm();
    for (double t = coarse; t < t_max; t += coarse) {
        if (!solid(t)) continue;
        for (double u = std::max(t - coarse, fine); u <= t; u += fine)
            if (solid(u)) return u;
        return t;
    }
    return std::numeric_limits<double>::infinity();
}

TEST(Scene, CastAgreesWithDenseSampling) {
    const Scene scene(testing::small_room());
    Rng rng(7);
    int compared = 0;
    for (int i = 0; i < 150; ++i) {
        const Eigen::Vector3d o(rng.uniform(0.3, 5.7), rng.uniform(0.3, 4.7),
                                rng.uniform(0.05, 1.2));
        if (scene.prism_at(o.head<2>()) >= 0) continue;
        const double a = rng.uniform(-M_PI, M_PI), e = rng.uniform(-0.6, 0.4);
        const Eigen::Vector3d d(std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e));
        const Hit hit = scene.cast(o, d, 20.0);
        ASSERT_TRUE(hit.hit());
        const double ref = dense_first_hit(scene, o, d, 20.0);
        EXPECT_NEAR(hit.t, ref, 0.0015) << "ray " << i;
        ++compared;
    }
    EXPECT_GT(compared, 100);
}

/// Every prism tested against the ray, no grid: what the grid walk (with its jumps over empty
/// blocks of cells) must reproduce exactly.
Hit brute_force_cast(const Scene& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                     double t_max) {
    Hit best;
    best.t = t_max;
    if (d.z() < 0.0 && -o.z() / d.z() < best.t) {
        best.t = -o.z() / d.z();
        best.surface = Surface::kFloor;
    }
    const auto& ceiling = scene.world().ceiling_height_m;
    if (ceiling && d.z() > 0.0 && (*ceiling - o.z()) / d.z() < best.t) {
        best.t = (*ceiling - o.z()) / d.z();
        best.surface = Surface::kCeiling;
    }
    for (std::size_t i = 0; i < scene.prisms().size(); ++i)
        if (intersect_prism(scene.prisms()[i], o, d, 1e-7, best)) best.prism = static_cast<int>(i);
    return best;
}

TEST(Scene, GridWalkFindsTheSameHitAsTestingEveryPrism) {
    const Scene scene(io::load_world("lab"));
    Rng rng(11);
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector3d o(rng.uniform(-1.0, 11.0), rng.uniform(-1.0, 9.0),
                                rng.uniform(0.05, 2.0));
        const double a = rng.uniform(-M_PI, M_PI), e = rng.uniform(-0.5, 0.3);
        // Some rays exactly along the grid axes and exactly horizontal.
        const double az = i % 10 == 0 ? std::round(a / (0.5 * M_PI)) * 0.5 * M_PI : a;
        const double el = i % 7 == 0 ? 0.0 : e;
        const Eigen::Vector3d d(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el),
                                std::sin(el));
        const Hit hit = scene.cast(o, d, 30.0);
        const Hit ref = brute_force_cast(scene, o, d, 30.0);
        ASSERT_EQ(hit.surface, ref.surface) << "ray " << i;
        // (Coplanar faces of two walls at a corner may tie: compare hit or not, not which.)
        ASSERT_EQ(hit.prism >= 0, ref.prism >= 0) << "ray " << i;
        ASSERT_DOUBLE_EQ(hit.t, ref.t) << "ray " << i;
    }
}

TEST(Scene, WalkStartingWhereTheRayIsClearFindsTheSameHit) {
    // The renderer starts each grid walk at a lower bound on the distance to the obstacles in
    // the ray's bearing. Here the bound is the distance from the origin to the nearest
    // obstacle: the hit must be bit for bit the one of the full walk, and a start beyond the
    // true hit must be able to miss it (so the start is really used).
    const Scene scene(io::load_world("lab"));
    Rng rng(13);
    int compared = 0, missed_when_started_late = 0;
    for (int i = 0; i < 2000; ++i) {
        const Eigen::Vector3d o(rng.uniform(0.2, 9.8), rng.uniform(0.2, 7.8),
                                rng.uniform(0.05, 1.5));
        const double clearance = scene.distance_to_obstacle(o.head<2>());
        if (!(clearance > 0.01)) continue;
        const double a = rng.uniform(-M_PI, M_PI), e = rng.uniform(-0.4, 0.3);
        const Eigen::Vector3d d(std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e));
        const double plan = std::hypot(d.x(), d.y());
        const Hit full = scene.cast(o, d, 30.0);
        const Hit clear = scene.cast(o, d, 30.0, (clearance - 1e-3) / plan);
        ASSERT_EQ(clear.surface, full.surface) << "ray " << i;
        ASSERT_EQ(clear.prism, full.prism) << "ray " << i;
        ASSERT_EQ(clear.t, full.t) << "ray " << i;
        ++compared;
        if (full.prism >= 0 && scene.cast(o, d, 30.0, full.t + 1.0).prism != full.prism)
            ++missed_when_started_late;
    }
    EXPECT_GT(compared, 1000);
    EXPECT_GT(missed_when_started_late, 100);
}

TEST(Scene, OccludedAgreesWithTestingEveryPrism) {
    // Segments between random points of the lab, most of them long (the grid walk's jumps over
    // empty cells, its height culling and its skipping of prisms already tested all apply).
    const Scene scene(io::load_world("lab"));
    Rng rng(5);
    int blocked = 0;
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector3d a(rng.uniform(0.1, 9.9), rng.uniform(0.1, 7.9),
                                rng.uniform(0.02, 2.7));
        const Eigen::Vector3d b(rng.uniform(0.1, 9.9), rng.uniform(0.1, 7.9),
                                rng.uniform(0.02, 2.7));
        Hit ref;
        ref.t = 1.0 - 1e-6;
        bool any = false;
        for (const Prism& p : scene.prisms()) any = intersect_prism(p, a, b - a, 1e-7, ref) || any;
        ASSERT_EQ(scene.occluded(a, b), any) << "segment " << i;
        blocked += any ? 1 : 0;
    }
    EXPECT_GT(blocked, 300);
    EXPECT_LT(blocked, 2700);
}

TEST(Scene, FloorCeilingCastIgnoresObstacles) {
    const Scene scene(testing::small_room());
    // Down through the first box: cast stops on its top, the floor/ceiling cast on the floor.
    Hit hit = scene.cast_floor_ceiling({3.0, 2.5, 1.5}, {0, 0, -1});
    EXPECT_EQ(hit.surface, Surface::kFloor);
    EXPECT_DOUBLE_EQ(hit.t, 1.5);
    EXPECT_EQ(hit.prism, -1);
    hit = scene.cast_floor_ceiling({2.0, 4.0, 0.3}, {0, 0, 2});
    EXPECT_EQ(hit.surface, Surface::kCeiling);
    EXPECT_DOUBLE_EQ(hit.t, 1.1);
    EXPECT_FALSE(scene.cast_floor_ceiling({1.0, 1.0, 0.3}, {1, 0, 0}).hit());
    EXPECT_FALSE(scene.cast_floor_ceiling({1.0, 1.0, 0.3}, {0, 0, -1}, 0.2).hit());  // t_max
}

TEST(Scene, HitsAThinLegAndTheTableTop) {
    const Scene scene(testing::small_room());
    // Horizontal ray at 0.2 m straight at the 12 mm leg at (2.6, 1.5).
    Hit hit = scene.cast({1.0, 1.5, 0.2}, {1, 0, 0});
    EXPECT_EQ(hit.surface, Surface::kSide);
    EXPECT_NEAR(hit.t, 1.6 - 0.012, 1e-9);
    // Above the leg's top it passes.
    hit = scene.cast({1.0, 1.5, 0.5}, {1, 0, 0});
    EXPECT_GT(hit.t, 2.0);
    // Looking up from under the table top: its bottom face at 0.7 m.
    hit = scene.cast({2.0, 4.0, 0.3}, {0, 0, 1});
    EXPECT_EQ(hit.surface, Surface::kBottom);
    EXPECT_NEAR(hit.t, 0.4, 1e-9);
    // Looking down onto the first box's top.
    hit = scene.cast({3.0, 2.5, 1.5}, {0, 0, -1});
    EXPECT_EQ(hit.surface, Surface::kTop);
    EXPECT_NEAR(hit.t, 1.0, 1e-9);
}

TEST(Scene, DistanceAndCollision) {
    const Scene scene(testing::small_room());
    // 0.3 m right of the first box's +x face (box 0.6 x 0.4 at (3, 2.5)).
    EXPECT_NEAR(scene.distance_to_obstacle({3.6, 2.5}), 0.3, 1e-9);
    EXPECT_LT(scene.distance_to_obstacle({3.0, 2.5}), 0.0);
    EXPECT_TRUE(scene.in_collision({3.0, 2.5}));
    EXPECT_TRUE(scene.in_collision({3.5, 2.5}, 0.25));
    EXPECT_FALSE(scene.in_collision({3.5, 2.5}, 0.15));
    // The table top is above a 0.5 m robot: no collision under it.
    EXPECT_FALSE(scene.in_collision({2.0, 4.0}, 0.1, 0.5));
    EXPECT_TRUE(scene.in_collision({2.0, 4.0}, 0.1));
    EXPECT_EQ(scene.prism_at({3.0, 2.5}), 4);  // four walls come first
    EXPECT_EQ(scene.prism_at({1.0, 1.0}), -1);
}

TEST(Scene, OccludedSegments) {
    const Scene scene(testing::small_room());
    EXPECT_TRUE(scene.occluded({2.0, 2.5, 0.1}, {4.0, 2.5, 0.1}));   // through the box
    EXPECT_FALSE(scene.occluded({2.0, 2.5, 0.6}, {4.0, 2.5, 0.6}));  // over it
    EXPECT_FALSE(scene.occluded({1.0, 1.0, 0.1}, {1.5, 1.0, 0.1}));
}

TEST(Scene, BadWorldThrows) {
    World w = testing::small_room();
    w.walls[0].to = w.walls[0].from;
    EXPECT_THROW(Scene{w}, std::invalid_argument);
}

TEST(Prism, OverlapTests) {
    Box a{{0, 0}, {1, 1}, 0.0, 1.0, 0.0, 0};
    Box b = a;
    b.center = {1.0, 0.0};  // touching faces
    EXPECT_FALSE(prisms_overlap(to_prism(a), to_prism(b)));
    b.center = {0.9, 0.0};
    EXPECT_TRUE(prisms_overlap(to_prism(a), to_prism(b)));
    b.center = {1.2, 0.0};
    b.yaw_rad = M_PI / 4;  // the turned box's corner pokes 7 mm into a
    EXPECT_TRUE(prisms_overlap(to_prism(a), to_prism(b)));
    b.center = {1.25, 1.25};
    EXPECT_FALSE(prisms_overlap(to_prism(a), to_prism(b)));
}

}  // namespace
}  // namespace monoscan::sim
