// `monoscan plan`: shortest safe path in a map (docs/spatial.md)

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/map_picture.hpp"
#include "io/map_render.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/text.hpp"
#include "planning/astar.hpp"
#include "planning/costmap.hpp"

namespace monoscan::cli {

namespace {

struct PlanOptions {
    std::filesystem::path map, out, png;
    std::string start, goal;
    planning::PlanningConfig config;
};

Eigen::Vector2d parse_point(const std::string& text, const char* option) {
    std::stringstream ss(text);
    double x = 0.0, y = 0.0;
    char comma = 0;
    if (!(ss >> x >> comma >> y) || comma != ',' || !(ss >> std::ws).eof())
        throw UsageError(std::string(option) + ": expected x,y in metres, got '" + text + "'");
    if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x) > io::kMaxCoordinateM ||
        std::abs(y) > io::kMaxCoordinateM)
        throw UsageError(std::string(option) + ": '" + text +
                         "' is not finite or beyond the limit of +-" +
                         io::format_number(io::kMaxCoordinateM) + " m");
    return {x, y};
}

void run_plan(const PlanOptions& o) {
    const Eigen::Vector2d start = parse_point(o.start, "--start");
    const Eigen::Vector2d goal = parse_point(o.goal, "--goal");
    try {
        o.config.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const io::LoadedMap map = io::read_occupancy_map(o.map);
    const planning::Costmap costmap = planning::make_costmap(map.grid, map.config, o.config);
    planning::GridPlanner planner(costmap, o.config.inflation_cost);
    const planning::PlanResult result = planner.plan_world(start, goal);
    if (!result.found())
        throw Error(o.map.string(), 0,
                    std::string("no path from ") + o.start + " to " + o.goal + ": " +
                        planning::to_string(result.status));

    std::ostringstream csv;
    csv << "index,x,y\n" << std::setprecision(10);
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < result.cells.size(); ++i) {
        const Eigen::Vector2d p = costmap.geometry.center_of(result.cells[i]);
        points.push_back(p);
        csv << i << ',' << p.x() << ',' << p.y() << '\n';
    }
    io::write_file_atomic(o.out, csv.str());
    std::filesystem::path png = o.png;
    if (png.empty()) png = std::filesystem::path(o.out).replace_extension(".png");
    // The known part of the map around the path, with the robot's size at start and goal.
    std::vector<Eigen::Vector2d> shown = points;
    shown.push_back(start);
    shown.push_back(goal);
    io::MapPicture pic = io::map_picture(map.grid, 1.0, shown);
    io::draw_polyline(pic.image, pic.view, pic.scale, points, {0, 0, 255}, 2);
    io::draw_pose(pic.image, pic.view, pic.scale, Pose2(start.x(), start.y(), 0.0), {0, 160, 0},
                  o.config.robot_radius_m);
    io::draw_pose(pic.image, pic.view, pic.scale, Pose2(goal.x(), goal.y(), 0.0), {255, 0, 0},
                  o.config.robot_radius_m);
    io::draw_start_end(pic.image, pic.view, pic.scale, start, goal, {0, 160, 0}, {255, 0, 0});
    auto legend = io::map_legend_cells();
    legend.insert(legend.end(), {{cv::Scalar(0, 0, 255), "path"},
                                 {cv::Scalar(0, 160, 0), "start (circle)"},
                                 {cv::Scalar(255, 0, 0), "goal (square)"}});
    io::write_image_atomic(png, io::finish_map_picture(pic, legend));
    std::cout << "plan: " << result.cells.size() << " cells, length " << result.length_m
              << " m, cost " << result.cost << ", " << result.expanded << " nodes expanded; wrote "
              << o.out.string() << " and " << png.string() << '\n';
}

}  // namespace

void register_plan(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("plan", "shortest safe path (A* on an inflated costmap)");
    auto o = std::make_shared<PlanOptions>();
    cmd->add_option("--map", o->map, "map_server YAML of the map")->required();
    cmd->add_option("--start", o->start, "start x,y in metres (map frame)")->required();
    cmd->add_option("--goal", o->goal, "goal x,y in metres (map frame)")->required();
    cmd->add_option("--out", o->out, "path CSV (index,x,y)")->required()->check(non_empty_path());
    cmd->add_option("--png", o->png, "picture of the path over the map (default: <out>.png)");
    cmd->add_option("--robot-radius", o->config.robot_radius_m, "metres")
        ->capture_default_str()
        ->check(in_range(0.0, 100.0));
    cmd->add_option("--margin", o->config.safety_margin_m, "safety band beyond the radius, metres")
        ->capture_default_str()
        ->check(in_range(0.0, 100.0));
    cmd->add_option("--inflation-cost", o->config.inflation_cost,
                    "extra cost per metre at the inner edge of the safety band")
        ->capture_default_str()
        ->check(in_range(0.0, 1e6));
    cmd->callback([o] { run_plan(*o); });
}

}  // namespace monoscan::cli
