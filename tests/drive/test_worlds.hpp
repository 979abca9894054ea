#pragma once
// Worlds for the drive tests, built from the simulator tests' small room (tests/sim).

#include "../sim/test_world.hpp"
#include "sim/world.hpp"

namespace monoscan::drive::testing {

/// A square room of `size_m` with nothing but its four walls and two lights; no shadows, no
/// sensor noise (fast, deterministic frames).
inline sim::World empty_room(double size_m) {
    sim::World w = sim::testing::small_room();
    w.walls.clear();
    w.boxes.clear();
    w.cylinders.clear();
    const Eigen::Vector2d c[4] = {{0, 0}, {size_m, 0}, {size_m, size_m}, {0, size_m}};
    for (int i = 0; i < 4; ++i) w.walls.push_back({c[i], c[(i + 1) % 4], 2.5, 0.1, 1});
    w.lights = {{{0.3 * size_m, 0.5 * size_m, 2.4}, 2.5, 0.2, {1, 1, 1}},
                {{0.7 * size_m, 0.5 * size_m, 2.4}, 2.5, 0.2, {1, 1, 1}}};
    w.start = Pose2(0.5 * size_m, 0.5 * size_m, 0.3);
    w.waypoints.clear();
    w.render.shadows = false;
    w.render.noise_read = 0.0;
    w.render.noise_shot = 0.0;
    w.render.exposure_drift = 0.0;
    return w;
}

}  // namespace monoscan::drive::testing
