#pragma once
// A small hand-built world for the simulator tests: a 6 x 5 m room with a box, a rotated box,
// a cylinder, a thin leg and an elevated table top.

#include "sim/world.hpp"

namespace monoscan::sim::testing {

inline World small_room() {
    World w;
    w.name = "test-room";
    Material carpet{
        "carpet", MaterialKind::kCarpet, {0.35f, 0.3f, 0.25f}, {0.6f, 0.55f, 0.5f}, 0.1, 0.35, 1.0};
    Material paint{"paint", MaterialKind::kPaint, {0.7f, 0.7f, 0.68f}, {0.5f, 0.5f, 0.5f}, 0.5, 0.2,
                   0.8};
    Material wood{"wood", MaterialKind::kWood, {0.5f, 0.35f, 0.2f}, {0.3f, 0.2f, 0.1f}, 0.15, 0.5,
                  0.6};
    w.materials = {carpet, paint, wood};
    w.floor_material = 0;
    const Eigen::Vector2d c[4] = {{0, 0}, {6, 0}, {6, 5}, {0, 5}};
    for (int i = 0; i < 4; ++i) w.walls.push_back({c[i], c[(i + 1) % 4], 2.5, 0.1, 1});
    w.boxes.push_back({{3.0, 2.5}, {0.6, 0.4}, 0.0, 0.5, 0.0, 2});
    w.boxes.push_back({{4.2, 1.2}, {0.5, 0.5}, 0.6, 0.8, 0.0, 1});
    w.boxes.push_back({{2.0, 4.0}, {0.8, 0.5}, 0.0, 0.03, 0.7, 2});  // table top
    w.cylinders.push_back({{4.5, 3.5}, 0.2, 0.9, 0.0, 1});
    w.cylinders.push_back({{2.6, 1.5}, 0.012, 0.45, 0.0, 2});  // a chair leg
    w.lights.push_back({{2.0, 2.0, 2.4}, 2.5, 0.2, {1, 1, 1}});
    w.lights.push_back({{4.5, 3.0, 2.4}, 2.5, 0.2, {1, 1, 1}});
    w.ceiling_height_m = 2.5;
    w.start = Pose2(1.0, 1.0, 0.3);
    w.waypoints = {{1.0, 1.0}, {5.0, 1.0}, {5.0, 4.2}, {1.0, 4.2}};
    return w;
}

/// A 160x120 version of the default webcam (same field of view).
inline CameraModel small_camera() {
    CameraModel cam = World::default_camera();
    cam.width = 160;
    cam.height = 120;
    cam.fx *= 0.25;
    cam.fy *= 0.25;
    cam.cx = 79.5;
    cam.cy = 59.5;
    return cam;
}

}  // namespace monoscan::sim::testing
