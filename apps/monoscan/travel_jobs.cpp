#include "travel_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/camera_model.hpp"
#include "core/error.hpp"
#include "drive/camera_scans.hpp"
#include "drive/travel_time.hpp"
#include "io/atomic_file.hpp"
#include "io/progress.hpp"
#include "io/world_yaml.hpp"
#include "sim/builtin_worlds.hpp"
#include "sim/renderer.hpp"

namespace monoscan::cli {

namespace {

std::vector<double> parse_numbers(const std::string& text, std::size_t n, const char* option) {
    std::vector<double> v;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        std::size_t used = 0;
        double x = 0.0;
        try {
            x = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size() || !std::isfinite(x))
            throw UsageError(std::string(option) + ": '" + text + "' is not " + std::to_string(n) +
                             " numbers separated by commas");
        v.push_back(x);
    }
    if (v.size() != n)
        throw UsageError(std::string(option) + ": '" + text + "' is not " + std::to_string(n) +
                         " numbers separated by commas");
    return v;
}

}  // namespace

void run_travel(const TravelOptions& o, const GlobalOptions& global) {
    const std::vector<double> goal_xy = parse_numbers(o.goal, 2, "--goal");
    int width = 0, height = 0;
    char x = 0;
    std::istringstream size_in(o.size);
    if (!(size_in >> width >> x >> height) || x != 'x' || width < 32 || height < 24 ||
        width > 4096 || height > 4096)
        throw UsageError("--size: '" + o.size + "' is not WxH (32x24 to 4096x4096)");
    const drive::SweepPolicy policy = o.policy == "sweep-every" ? drive::SweepPolicy::kEveryDistance
                                                                : drive::SweepPolicy::kOnTrigger;
    sim::World world = io::load_world(o.world);
    const std::string source =
        sim::builtin_world_yaml(o.world) ? "worlds/" + o.world + ".yaml" : o.world;
    const Eigen::Vector2d goal(goal_xy[0], goal_xy[1]);
    if (o.obstacles > 0) {
        if (o.obstacle_area.empty())
            throw UsageError("--obstacles needs --obstacle-area x0,y0,x1,y1");
        const std::vector<double> a = parse_numbers(o.obstacle_area, 4, "--obstacle-area");
        drive::RandomObstacles ro;
        ro.count = o.obstacles;
        ro.lo = {std::min(a[0], a[2]), std::min(a[1], a[3])};
        ro.hi = {std::max(a[0], a[2]), std::max(a[1], a[3])};
        ro.keep_clear = {{world.start.x, world.start.y}, goal};
        ro.seed = o.seed;
        try {
            world = drive::with_random_obstacles(std::move(world), ro);
        } catch (const std::invalid_argument& e) {
            throw Error(source, 0, e.what());
        }
    }

    drive::TravelConfig config;
    config.drive.rate_hz = o.rate_hz;
    config.drive.duration_s = 60.0 * o.max_minutes;
    config.drive.seed = o.seed;
    config.drive.avoidance.goal_gain = o.goal_gain;
    config.drive.avoidance.slow_distance_m = o.slow_distance_m;
    config.sweep_time_s = o.sweep_time_s;
    config.sweep_every_m = o.sweep_every_m;
    config.seed = o.seed;
    config.selfsup.scan.range_max_m = world.render.range_max_m;
    try {
        config.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const CameraModel camera = drive::scaled_camera(world.camera, width, height);
    const sim::Renderer renderer(world, camera, world.render);
    const int total = static_cast<int>(std::lround(config.drive.duration_s * o.rate_hz));
    io::Progress progress("travel", static_cast<std::size_t>(total), global.quiet);
    drive::TravelResult r;
    try {
        r = drive::travel(renderer, world.start, goal, policy, config,
                          [&](int, int) { progress.tick(); });
    } catch (const std::invalid_argument& e) {
        throw Error(source, 0, std::string("start: ") + e.what());
    }
    progress.finish();

    nlohmann::json j;
    j["world"] = world.name;
    j["policy"] = drive::sweep_policy_name(r.policy);
    j["seed"] = o.seed;
    j["obstacles"] = o.obstacles;
    j["image_width"] = width;
    j["image_height"] = height;
    j["reached"] = r.reached;
    j["drive_time_s"] = r.drive_time_s;
    j["sweeps"] = r.sweeps;
    j["sweep_time_s"] = config.sweep_time_s;
    j["travel_time_s"] = r.travel_time_s;
    j["collisions"] = r.collisions;
    j["distance_m"] = r.distance_m;
    j["camera_frames"] = r.camera_frames;
    j["range_only_frames"] = r.range_only_frames;
    j["sweep_at_s"] = r.sweep_at_s;
    if (!o.path.empty()) {
        std::ostringstream csv;
        csv << "t,x,y,theta,collision\n";
        for (const drive::DriveStep& s : r.steps)
            csv << s.time_s << ',' << s.pose.x << ',' << s.pose.y << ',' << s.pose.theta << ','
                << (s.new_contact ? 1 : 0) << '\n';
        io::write_file_atomic(o.path, csv.str());
    }
    nlohmann::json boxes = nlohmann::json::array();
    for (const sim::Box& b : world.boxes) boxes.push_back({b.center.x(), b.center.y()});
    j["box_centres"] = boxes;
    const std::string text = j.dump(2) + "\n";
    if (o.json.empty()) {
        std::cout << text;
        return;
    }
    io::write_file_atomic(o.json, text);
    std::cout << drive::sweep_policy_name(r.policy) << " in '" << world.name
              << "': " << (r.reached ? "reached the goal" : "did not reach the goal") << ", "
              << r.travel_time_s << " s (" << r.drive_time_s << " s driving, " << r.sweeps
              << " sweeps), " << r.collisions << " collisions -> " << o.json.string() << "\n";
}

}  // namespace monoscan::cli
