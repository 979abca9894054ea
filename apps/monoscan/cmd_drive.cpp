// `monoscan drive`: drive the simulated robot on camera scans alone (docs/spatial.md, "Camera
// scans in the simulator"). The loop lives in drive/drive_loop.hpp; this file reads the world
// and the model, and writes the path picture, the path CSV, the summary JSON and the true map.

#include <memory>

#include "commands.hpp"
#include "drive_jobs.hpp"

namespace monoscan::cli {

void register_drive(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand("drive", "drive the simulated robot on camera scans alone");
    auto o = std::make_shared<DriveOptions>();
    cmd->add_option("--world", o->world, "built-in world (corridors, hall, lab, playpen) or file")
        ->required();
    cmd->add_option("--minutes", o->minutes,
                    "simulated minutes to drive (0 = only write the true map)")
        ->capture_default_str();
    cmd->add_option("--model", o->model,
                    "PixelLaser model from 'monoscan train' (its image size sets the camera's)");
    cmd->add_option("--seed", o->seed, "seed: sensor noise, recovery turns, wander drift")
        ->capture_default_str();
    cmd->add_option("--rate", o->rate_hz, "camera scans per simulated second")
        ->capture_default_str();
    cmd->add_option("--columns", o->columns, "image columns (beams) per scan: N or all")
        ->capture_default_str();
    cmd->add_option("--goals", o->goals, "goals to visit in turn, 'x,y;x,y' (default: wander)");
    cmd->add_option("--scans", o->scans,
                    "camera (PixelLaser on rendered frames) or truth (the true boundary)")
        ->capture_default_str();
    cmd->add_option("--memory", o->memory_s,
                    "seconds of past scan hits the controller also sees (0 = current scan only)")
        ->capture_default_str();
    cmd->add_option("--speckle-range", o->speckle_range_m,
                    "drop lone hits nearer than this, metres (0 = keep every hit)")
        ->capture_default_str();
    cmd->add_option("--out", o->out,
                    "output folder: path.png, path.csv, summary.json, true_map.{yaml,pgm,png}")
        ->required();
    cmd->callback([o, &global] { run_drive(*o, global); });
}

}  // namespace monoscan::cli
