// `monoscan sim`: render a ground-truth dataset from a simulated world (docs/sim.md)

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "sim/builtin_worlds.hpp"
#include "sim_jobs.hpp"

namespace monoscan::cli {

void register_sim(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand("sim", "render a ground-truth dataset from a simulated world");
    auto o = std::make_shared<SimOptions>();
    std::string names;
    for (const auto& n : sim::builtin_world_names()) names += (names.empty() ? "" : ", ") + n;
    cmd->add_option("--world", o->world, "built-in world (" + names + ") or world YAML file")
        ->required();
    cmd->add_option("--out", o->out, "output dataset folder")->required()->check(non_empty_path());
    cmd->add_option("--frames", o->frames, "number of frames")
        ->capture_default_str()
        ->check(in_range(1, 1000000));
    cmd->add_option("--seed", o->seed, "random seed (same seed, same bytes)")
        ->capture_default_str();
    cmd->add_option("--trajectory", o->trajectory,
                    "waypoints or wander (default: the world's waypoints, else wander)");
    cmd->add_option("--rate", o->rate_hz, "frames per second")
        ->capture_default_str()
        ->check(bounds_check(0.0, true, 1000.0));
    cmd->add_option("--speed", o->speed_mps, "robot speed, m/s")
        ->capture_default_str()
        ->check(in_range(0.0, 100.0));
    cmd->add_option("--size", o->size, "image size WxH (same field of view), e.g. 320x240");
    cmd->add_option("--camera-height", o->camera_height_m, "camera height above the floor, m")
        ->check(bounds_check(0.0, true, 100.0));
    cmd->add_option("--pitch", o->pitch_deg, "camera pitch, degrees (> 0 looks down)")
        ->check(in_range(-90.0, 90.0));
    cmd->add_flag("--omni", o->omni,
                  "omnidirectional camera (a mirror ring; truth per panorama column)");
    cmd->add_flag("--no-shadows", o->no_shadows, "no shadows");
    cmd->add_flag("--no-noise", o->no_noise, "no sensor noise");
    cmd->add_flag("--no-vignetting", o->no_vignetting, "no vignetting");
    cmd->add_flag("--no-auto-exposure", o->no_auto_exposure, "fixed exposure");
    cmd->add_option("--motion-blur", o->motion_blur, "motion blur sub-frames (0 = off)")
        ->check(in_range(0, 64));
    cmd->add_option("--shutter", o->shutter_s,
                    "exposure time for --motion-blur, seconds (default: the world's, 0.03)")
        ->check(in_range(0.0, 1.0));
    cmd->add_option("--jpeg", o->jpeg, "JPEG round-trip quality (0 = off)")
        ->check(in_range(0, 100));
    cmd->add_option("--blur", o->blur, "optical blur sigma, pixels (0 = off)")
        ->check(in_range(0.0, 100.0));
    cmd->add_option("--laser-beams", o->laser_beams, "2-D laser beams")
        ->capture_default_str()
        ->check(in_range(2, 100000));
    cmd->add_option("--laser-fov", o->laser_fov_deg, "2-D laser field of view, degrees")
        ->capture_default_str()
        ->check(bounds_check(0.0, true, 360.0));
    cmd->add_flag("--no-sweep", o->no_sweep, "do not write the 3-D laser sweeps");
    cmd->add_option("--contact-sheet", o->contact_sheet,
                    "contact sheet PNG (default: <out>/contact_sheet.png)");
    cmd->add_option("--sheet-frames", o->sheet_frames, "frames on the contact sheet (0 = none)")
        ->capture_default_str()
        ->check(in_range(0, 100));
    cmd->add_option("--sheet-scale", o->sheet_scale, "contact sheet image scale")
        ->capture_default_str()
        ->check(bounds_check(0.0, true, 4.0));
    cmd->callback([o, &global] {
        run_sim(*o, global.quiet);
        std::cout << "wrote " << o->frames << " frames of '" << o->world << "' -> "
                  << o->out.string() << "\n";
    });
}

}  // namespace monoscan::cli
