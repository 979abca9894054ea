#pragma once
// The work of `monoscan travel` (cmd_travel.cpp registers its options): the world with its
// random obstacles, one trip (drive/travel_time.hpp) and its result JSON and path CSV.

#include <cstdint>
#include <filesystem>
#include <string>

#include "commands.hpp"
#include "planning/config.hpp"

namespace monoscan::cli {

struct TravelOptions {
    std::string world;
    std::string goal;  // x,y
    std::string policy = "sweep-every";
    int obstacles = 0;
    std::string obstacle_area;  // x0,y0,x1,y1
    std::uint64_t seed = 1;
    std::string size = "320x240";
    double rate_hz = 4.0;
    double sweep_time_s = 10.0;
    double sweep_every_m = 1.3;
    double max_minutes = 5.0;
    double goal_gain = 0.3;  // 1.0 (the controller's default) creeps in front of a box (docs)
    double slow_distance_m = planning::PlanningConfig{}.slow_distance_m;
    std::filesystem::path json, path;
};

/// One trip to o.goal under o.policy; the result JSON to o.json (printed when empty), the path
/// to o.path. Throws monoscan::Error naming the world, UsageError for bad options.
void run_travel(const TravelOptions& o, const GlobalOptions& global);

}  // namespace monoscan::cli
