#include "drive_jobs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/camera_model.hpp"
#include "core/error.hpp"
#include "drive/camera_scans.hpp"
#include "drive/drive_loop.hpp"
#include "drive/true_map.hpp"
#include "io/atomic_file.hpp"
#include "io/map_render.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/pixellaser_model.hpp"
#include "io/progress.hpp"
#include "io/world_yaml.hpp"
#include "jobs.hpp"
#include "scan/boundary_to_scan.hpp"
#include "sim/builtin_worlds.hpp"
#include "sim/renderer.hpp"

namespace monoscan::cli {

namespace {

std::vector<Eigen::Vector2d> parse_goals(const std::string& text) {
    std::vector<Eigen::Vector2d> goals;
    std::stringstream all(text);
    std::string item;
    while (std::getline(all, item, ';')) {
        if (item.empty()) continue;
        std::istringstream in(item);
        double x = 0, y = 0;
        char comma = 0;
        if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof() ||
            !std::isfinite(x) || !std::isfinite(y))
            throw UsageError("--goals: '" + item + "' is not x,y (goals separated by ';')");
        goals.emplace_back(x, y);
    }
    return goals;
}

// The driven path over the true map: grey path, red rings at collisions, green start, magenta
// end pose, blue goals.
cv::Mat draw_drive(const drive::TrueMap& truth, const drive::DriveResult& r,
                   const std::vector<Eigen::Vector2d>& goals, double radius_m) {
    const auto& g = truth.grid.geometry();
    const int scale =
        std::max(1, static_cast<int>(std::lround(800.0 / std::max(g.width(), g.height()))));
    cv::Mat image = io::render_grid(truth.grid, scale);
    std::vector<Eigen::Vector2d> path;
    for (const auto& s : r.steps) path.emplace_back(s.pose.x, s.pose.y);
    io::draw_polyline(image, g, scale, path, {200, 120, 0}, 1);
    const double px_per_m = scale / g.resolution();
    for (const auto& goal : goals)
        cv::drawMarker(image, io::to_pixel(g, scale, goal), {255, 0, 0}, cv::MARKER_CROSS, 12, 2);
    for (const auto& s : r.steps)
        if (s.new_contact)
            cv::circle(image, io::to_pixel(g, scale, {s.pose.x, s.pose.y}),
                       static_cast<int>(std::lround(radius_m * px_per_m)), {0, 0, 255}, 2);
    io::draw_pose(image, g, scale, r.steps.front().pose, {0, 180, 0}, radius_m);
    io::draw_pose(image, g, scale, r.steps.back().pose, {255, 0, 255}, radius_m);
    return image;
}

std::string path_csv(const drive::DriveResult& r) {
    std::ostringstream csv;
    csv << "t,x,y,theta,collision,touching,obstacle_distance\n" << std::setprecision(10);
    for (const auto& s : r.steps)
        csv << s.time_s << ',' << s.pose.x << ',' << s.pose.y << ',' << s.pose.theta << ','
            << (s.new_contact ? 1 : 0) << ',' << (s.touching ? 1 : 0) << ','
            << s.obstacle_distance_m << '\n';
    return csv.str();
}

}  // namespace

void run_drive(const DriveOptions& o, const GlobalOptions& global) {
    if (!(o.minutes >= 0.0) || !std::isfinite(o.minutes))
        throw UsageError("--minutes must be >= 0");
    if (o.scans != "camera" && o.scans != "truth")
        throw UsageError("--scans must be camera or truth");
    if (o.minutes > 0 && o.scans == "camera" && o.model.empty())
        throw UsageError("--model is required to drive on camera scans (or use --scans truth)");
    const int columns = parse_columns(o.columns);
    const std::vector<Eigen::Vector2d> goals = parse_goals(o.goals);

    sim::World world = io::load_world(o.world);
    const std::string source =
        sim::builtin_world_yaml(o.world) ? "worlds/" + o.world + ".yaml" : o.world;
    drive::DriveConfig config;
    config.rate_hz = o.rate_hz;
    config.duration_s = 60.0 * o.minutes;
    config.seed = o.seed;
    config.memory_s = o.memory_s;
    config.speckle_range_m = o.speckle_range_m;
    try {
        config.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }

    // The true map first: with --minutes 0 it is the only output (for localize / map --compare).
    const sim::Scene scene(world);
    drive::TrueMap truth;
    try {
        drive::TrueMapConfig tm;
        tm.below_height_m = config.robot_height_m;
        tm.reachable_from = Eigen::Vector2d(world.start.x, world.start.y);
        truth = drive::rasterize_true_map(scene, tm);
    } catch (const std::invalid_argument& e) {
        throw Error(source, 0, e.what());
    }
    io::write_occupancy_map(o.out / "true_map", truth.grid, truth.config);
    if (o.minutes == 0.0) {
        std::cout << "wrote the true map of '" << world.name << "' -> "
                  << (o.out / "true_map.yaml").string() << "\n";
        return;
    }

    // The camera: the world's, at the model's training size (same field of view).
    CameraModel camera = world.camera;
    std::optional<pipeline::PixelLaserModel> model;
    if (o.scans == "camera") {
        model = io::load_pixellaser_model(o.model);
        if (model->image_width > 0 &&
            (model->image_width != camera.width || model->image_height != camera.height))
            camera = drive::scaled_camera(camera, model->image_width, model->image_height);
    }
    const auto t_build = std::chrono::steady_clock::now();
    const sim::Renderer renderer(world, camera, world.render);
    std::unique_ptr<drive::ScanSource> scans;
    try {
        if (model)
            scans = std::make_unique<drive::CameraScanSource>(renderer, *model, columns, o.seed);
        else {
            scan::ScanConfig sc;
            sc.range_max_m = world.render.range_max_m;
            scans = std::make_unique<drive::TruthScanSource>(renderer, columns, sc);
        }
    } catch (const std::invalid_argument& e) {
        throw Error(o.model.string(), 0, e.what());
    }

    const int total = static_cast<int>(std::lround(config.duration_s * config.rate_hz));
    io::Progress progress("drive", static_cast<std::size_t>(total), global.quiet);
    drive::DriveResult r;
    try {
        r = drive::drive(scene, world.start, *scans, config, goals,
                         [&](int, int) { progress.tick(); });
    } catch (const std::invalid_argument& e) {
        throw Error(source, 0, std::string("start: ") + e.what());
    }
    progress.finish();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count();

    io::write_file_atomic(o.out / "path.csv", path_csv(r));
    io::write_image_atomic(o.out / "path.png", draw_drive(truth, r, goals, config.robot_radius_m));
    nlohmann::json j;
    j["world"] = world.name;
    j["scans"] = o.scans;
    if (model) j["model"] = o.model.string();
    j["image_width"] = camera.width;
    j["image_height"] = camera.height;
    j["columns"] = columns;
    j["rate_hz"] = config.rate_hz;
    j["seed"] = o.seed;
    j["memory_s"] = config.memory_s;
    j["speckle_range_m"] = config.speckle_range_m;
    j["minutes"] = o.minutes;
    j["frames"] = r.frames;
    j["distance_m"] = r.distance_m;
    j["collisions"] = r.collisions;
    j["min_clearance_m"] = r.min_clearance_m;
    j["min_obstacle_distance_m"] = r.min_obstacle_distance_m;
    j["robot_radius_m"] = config.robot_radius_m;
    j["mean_scan_ms"] = r.mean_scan_ms;
    j["goals"] = goals.size();
    j["goals_reached"] = r.goals_reached;
    j["wall_time_s"] = wall_s;
    io::write_file_atomic(o.out / "summary.json", j.dump(2) + "\n");
    std::cout << "drove " << o.minutes << " min in '" << world.name << "' on " << o.scans
              << " scans: " << r.frames << " frames, " << std::fixed << std::setprecision(1)
              << r.distance_m << " m, " << r.collisions << " collisions, min clearance "
              << std::setprecision(3) << r.min_clearance_m << " m, " << std::setprecision(2)
              << r.mean_scan_ms << " ms per scan -> " << o.out.string() << "\n";
}

}  // namespace monoscan::cli
