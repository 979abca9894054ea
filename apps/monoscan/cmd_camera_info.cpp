// `monoscan camera-info`: what a mounted camera can measure: the horizon, the range seen by
// each image row with its uncertainty for a given pixel error and the floor length one pixel
// covers, and the range beyond which one pixel spans more than a grid cell (Visual SLAM with
// cheap cameras 3). Prints the table and draws it as a PNG plot.

#include <memory>

#include "camera_info_jobs.hpp"
#include "commands.hpp"

namespace monoscan::cli {

void register_camera_info(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand(
        "camera-info",
        "range vs image row for a mounted camera, its uncertainty, and the range cutoff");
    auto o = std::make_shared<CameraInfoOptions>();
    cmd->add_option("--camera", o->camera, "camera YAML with mount_* keys")->required();
    cmd->add_option("--cell", o->cell_m, "grid cell size, metres (the cutoff)")
        ->capture_default_str();
    cmd->add_option("--sigma-px", o->sigma_px, "pixel error of the boundary row")
        ->capture_default_str();
    cmd->add_option("--column", o->column, "image column (default: cx)");
    cmd->add_option("--step", o->step, "print every step-th row")->capture_default_str();
    cmd->add_option("--max-range", o->max_range_m, "plot ranges up to this, metres")
        ->capture_default_str();
    cmd->add_option("--plot", o->plot, "PNG to draw the table into");
    cmd->callback([o] { run_camera_info(*o); });
}

}  // namespace monoscan::cli
