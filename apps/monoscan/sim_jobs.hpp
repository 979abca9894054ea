#pragma once
// The work of `monoscan sim` (cmd_sim.cpp registers its options): the world with the command
// line's overrides, the trajectory, and each frame rendered into a dataset (docs/sim.md).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace monoscan::cli {

struct SimOptions {
    std::string world;
    std::filesystem::path out;
    int frames = 100;
    std::uint64_t seed = 1;
    std::string trajectory;  // "" = waypoints when the world has them, else wander
    double rate_hz = 10.0;
    double speed_mps = 0.3;
    std::string size;  // WxH
    std::optional<double> camera_height_m, pitch_deg;
    bool no_shadows = false, no_noise = false, no_vignetting = false, no_auto_exposure = false;
    bool omni = false;
    int motion_blur = -1, jpeg = -1;
    double blur = -1.0;
    double shutter_s = -1.0;  // exposure time for motion blur, s (< 0: the world's)
    int laser_beams = 361;
    double laser_fov_deg = 180.0;
    bool no_sweep = false;
    std::filesystem::path contact_sheet;
    int sheet_frames = 4;
    double sheet_scale = 0.5;
};

/// Renders o.frames frames of o.world into the dataset folder o.out (staged: the files go into
/// place only when all are written). Throws monoscan::Error naming the world for a bad world,
/// UsageError for bad options.
void run_sim(const SimOptions& o, bool quiet);

}  // namespace monoscan::cli
