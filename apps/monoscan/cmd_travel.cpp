// `monoscan travel`: one trip of the travel-time experiment of Maier et al. (Table II,
// docs/selfsup-experiments.md): a robot that stops for a 3-D sweep every 1.3 m, or one that
// navigates on its self-supervised camera classifier and sweeps only when retraining. The
// trip lives in drive/travel_time.hpp; scripts/travel-time runs the paired series.

#include <memory>

#include "commands.hpp"
#include "travel_jobs.hpp"

namespace monoscan::cli {

void register_travel(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "travel", "one trip of the travel-time experiment (sweep every 1.3 m, or camera)");
    auto o = std::make_shared<TravelOptions>();
    cmd->add_option("--world", o->world, "built-in world or world file (starts at its start)")
        ->required();
    cmd->add_option("--goal", o->goal, "goal x,y, metres")->required();
    cmd->add_option("--policy", o->policy,
                    "sweep-every (stop for a sweep every --sweep-every m, drive on the range "
                    "sensor) or camera-trigger (drive on the camera, sweep when retraining)")
        ->check(CLI::IsMember({"sweep-every", "camera-trigger"}))
        ->capture_default_str();
    cmd->add_option("--obstacles", o->obstacles, "random boxes added to the world (seeded)")
        ->check(in_range(0, 20))
        ->capture_default_str();
    cmd->add_option("--obstacle-area", o->obstacle_area,
                    "rectangle for their centres, x0,y0,x1,y1 metres");
    cmd->add_option("--seed", o->seed, "seed: obstacles, sensor noise, recovery turns")
        ->capture_default_str();
    cmd->add_option("--size", o->size, "camera image size WxH (same field of view)")
        ->capture_default_str();
    cmd->add_option("--rate", o->rate_hz, "camera frames per simulated second")
        ->check(in_range(0.5, 30.0))
        ->capture_default_str();
    cmd->add_option("--sweep-time", o->sweep_time_s, "seconds standing still per 3-D sweep")
        ->check(in_range(0.0, 600.0))
        ->capture_default_str();
    cmd->add_option("--sweep-every", o->sweep_every_m, "sweep-every: metres between sweeps")
        ->check(greater_than(0.0))
        ->capture_default_str();
    cmd->add_option("--max-minutes", o->max_minutes, "give up after this much simulated driving")
        ->check(greater_than(0.0))
        ->capture_default_str();
    cmd->add_option("--goal-gain", o->goal_gain, "turn rate per radian of goal bearing, 1/s")
        ->check(in_range(0.0, 100.0))
        ->capture_default_str();
    cmd->add_option("--slow-distance", o->slow_distance_m,
                    "obstacles nearer than this in the path slow the robot, metres")
        ->check(greater_than(0.0))
        ->capture_default_str();
    cmd->add_option("--json", o->json, "write the result here (default: print it)");
    cmd->add_option("--path", o->path, "write the driven path here (CSV: t,x,y,theta,collision)");
    cmd->callback([o, &global] { run_travel(*o, global); });
}

}  // namespace monoscan::cli
