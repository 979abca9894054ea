// The catalogue's shared valid inputs and the helpers its cases use to make bad ones.

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "catalogue_cases.hpp"
#include "cli_harness.hpp"

namespace monoscan::catalogue {

void write_text(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << text;
}

std::string room_log(const std::string& pose3, const std::string& beams3,
                     const std::string& max_range) {
    return "# a tiny CARMEN log: three scans of five beams\n"
           "PARAM laser_front_laser_fov 90\n"
           "PARAM laser_front_laser_resolution 22.5\n"
           "PARAM robot_front_laser_max " +
           max_range +
           "\n"
           "FLASER 5 2.0 2.1 2.2 2.1 2.0 1.0 1.0 0.0 1.0 1.0 0.0 100.0 host 100.0\n"
           "FLASER 5 2.0 2.1 2.2 2.1 2.0 1.2 1.0 0.0 1.2 1.0 0.0 100.1 host 100.1\n"
           "FLASER " +
           beams3 + " " + pose3 + " 100.2 host 100.2\n";
}

std::string world_yaml(const std::string& extra_wall, const std::string& extra) {
    return "name: tiny\n"
           "materials:\n"
           "  carpet: {type: carpet, color: [0.3, 0.3, 0.3]}\n"
           "  wall: {type: paint, color: [0.8, 0.8, 0.8]}\n"
           "floor: {material: carpet}\n"
           "walls:\n"
           "  - {from: [0, 0], to: [4, 0], height: 2, thickness: 0.1, material: wall}\n"
           "  - {from: [4, 0], to: [4, 3], height: 2, thickness: 0.1, material: wall}\n"
           "  - {from: [4, 3], to: [0, 3], height: 2, thickness: 0.1, material: wall}\n"
           "  - {from: [0, 3], to: [0, 0], height: 2, thickness: 0.1, material: wall}\n" +
           extra_wall + "start: {pose: [1, 1.5, 0]}\n" + extra;
}

std::string camera_opencv(const std::string& fx, const std::string& extra) {
    return "%YAML:1.0\n---\n"
           "image_width: 160\n"
           "image_height: 120\n"
           "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
           "   data: [ " +
           fx +
           ", 0., 80., 0., 200., 60., 0., 0., 1. ]\n"
           "distortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 1\n   dt: d\n"
           "   data: [ 0., 0., 0., 0., 0. ]\n"
           "mount_height_m: 0.3\n"
           "mount_pitch_deg: 15.\n" +
           extra;
}

std::string camera_ros(const std::string& data, const std::string& extra) {
    return "image_width: 160\n"
           "image_height: 120\n"
           "camera_name: webcam\n"
           "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [" +
           data +
           "]\n"
           "distortion_model: plumb_bob\n"
           "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [0, 0, 0, 0, 0]\n"
           "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
           "projection_matrix:\n  rows: 3\n  cols: 4\n"
           "  data: [200, 0, 80, 0, 0, 200, 60, 0, 0, 0, 1, 0]\n"
           "mount_pitch_deg: 15\n" +
           extra;
}

std::string map_yaml(const std::string& resolution, const std::string& origin,
                     const std::string& extra) {
    return "image: map.pgm\nresolution: " + resolution + "\norigin: " + origin +
           "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

namespace {
// A 40 x 40 P5 map: free inside, a wall all round.
std::string map_pgm() {
    std::string pgm = "P5\n40 40\n255\n";
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x)
            pgm.push_back(static_cast<char>(x == 0 || y == 0 || x == 39 || y == 39 ? 0 : 254));
    return pgm;
}

void run_or_throw(const fs::path& root, const std::string& args) {
    const cli_test::CmdResult r = cli_test::run_monoscan(root, args);
    if (r.code != 0) throw std::runtime_error("fixture: monoscan " + args + ": " + r.err);
}
}  // namespace

void make_fixture(const fs::path& root) {
    for (const char* entry : {"lab", "other", "scans", "model.yaml"}) fs::remove_all(root / entry);
    const std::string q = "'" + root.string() + "/";
    const std::string sim = " --frames 3 --size 160x120 --no-sweep --sheet-frames 0";
    run_or_throw(root, "sim --world lab --out " + q + "lab'" + sim + " --trajectory waypoints");
    run_or_throw(root,
                 "sim --world lab --out " + q + "other'" + sim + " --trajectory wander --seed 2");
    run_or_throw(root, "train --dataset " + q + "lab' --out " + q + "model.yaml'");
    run_or_throw(root, "scan --model " + q + "model.yaml' --dataset " + q +
                           "lab' --columns 8 --out " + q + "scans'");
    write_text(root / "room.log", room_log());
    write_text(root / "map.yaml", map_yaml());
    write_text(root / "map.pgm", map_pgm());
    write_text(root / "camera.yml", camera_opencv());
    fs::remove(root / "stdout.txt");
    fs::remove(root / "stderr.txt");
}

void write_valid_inputs(const fs::path& dir, const Fixture&) {
    write_text(dir / "world.yaml", world_yaml());
    write_text(dir / "ros.yaml", camera_ros());
    write_text(dir / "map.yaml", map_yaml());
    write_text(dir / "map.pgm", map_pgm());
}

std::vector<std::string> valid_commands() {
    return {
        "scan --model {model} --dataset {data} --columns 8 --out {dir}/s",
        "eval --dataset {data} --scans {dir}/s --json {dir}/m.json",
        "map --log {log} --out {dir}/m",
        "map --dataset {data} --scans {scans} --out {dir}/m2",
        "plan --map {dir}/map.yaml --start 1,1 --goal 3,3 --out {dir}/p.csv",
        "camera-info --camera {camera}",
        "camera-info --camera {dir}/ros.yaml",
        "sim --world {dir}/world.yaml --out {dir}/w --frames 1 --size 40x30 --no-sweep "
        "--sheet-frames 0",
    };
}

void edited_copy(const fs::path& dir, const Fixture& f, const std::string& name,
                 const std::string& out, const std::string& from, const std::string& to) {
    std::ifstream in(f.root / name, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find(from);
    if (at == std::string::npos)
        throw std::runtime_error("catalogue: '" + from + "' is not in " + name);
    text.replace(at, from.size(), to);
    write_text(dir / out, text);
}

void edited_dataset(const fs::path& dir, const Fixture& f, const std::string& file,
                    const std::string& from, const std::string& to) {
    fs::copy(f.root / "lab", dir / "ds", fs::copy_options::recursive);
    edited_copy(dir, Fixture{dir}, "ds/" + file, "ds/" + file, from, to);
}

}  // namespace monoscan::catalogue
