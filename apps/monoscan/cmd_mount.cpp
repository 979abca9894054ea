// `monoscan mount`: the camera's height, pitch and roll above the floor, from a depth image's
// floor plane, a chessboard lying on the floor, or (image row, distance) pairs; written into the
// camera YAML's mount_* keys.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "core/camera_model.hpp"
#include "core/error.hpp"
#include "io/camera_yaml.hpp"
#include "mount_jobs.hpp"

namespace monoscan::cli {
namespace {

void run(const MountOptions& o, const GlobalOptions& global) {
    const CameraModel cam = io::read_camera_yaml(o.camera);
    print_mounting("before", cam.mounting);
    CameraMounting mounting;
    if (o.from == "depth")
        mounting = mounting_from_depth(o, cam, global.quiet);
    else if (o.from == "board")
        mounting = mounting_from_board(o, cam);
    else
        mounting = mounting_from_pairs(o, cam);
    print_mounting("mounting", mounting);
    CameraModel out = cam;
    out.mounting.height_m = mounting.height_m;
    out.mounting.pitch_rad = mounting.pitch_rad;
    out.mounting.roll_rad = mounting.roll_rad;
    try {
        out.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(std::string("the estimated mounting is impossible: ") + e.what());
    }
    if (o.dry_run) return;
    const std::filesystem::path target = o.out.empty() ? o.camera : o.out;
    io::write_camera_yaml(target, out, io::read_calibration_record(o.camera));
    std::printf("wrote %s\n", target.string().c_str());
}

}  // namespace

void register_mount(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "mount",
        "estimate the camera's height, pitch and roll from the floor and write them "
        "into the camera YAML");
    auto o = std::make_shared<MountOptions>();
    cmd->add_option("--camera", o->camera, "camera YAML (intrinsics; mounting is updated)")
        ->required();
    cmd->add_option("--from", o->from, "depth | board | pairs")
        ->required()
        ->check(CLI::IsMember({"depth", "board", "pairs"}));
    cmd->add_option("--out", o->out, "camera YAML to write (default: --camera, in place)");
    cmd->add_option("--depth", o->depth, "16-bit depth image(s) (--from depth)");
    cmd->add_option("--depth-scale", o->depth_scale_m, "metres per depth unit (TUM: 0.0002)")
        ->capture_default_str()
        ->check(greater_than(0.0));
    cmd->add_option("--image", o->image, "image of a chessboard lying on the floor (--from board)");
    cmd->add_option("--board", o->board, "inner corners <cols>x<rows> (--from board)");
    cmd->add_option("--square", o->square_m, "square side, metres (--from board)");
    cmd->add_option("--pair", o->pairs,
                    "<row>,<distance_m>: image row of a floor point in --column and its measured "
                    "distance from the point below the camera (--from pairs, >= 5)");
    cmd->add_option("--column", o->column, "image column of the pairs (default: cx)");
    cmd->add_flag("--dry-run", o->dry_run, "print the mounting, write nothing");
    cmd->callback([o, &global] { run(*o, global); });
}

}  // namespace monoscan::cli
