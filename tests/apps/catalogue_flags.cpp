// Catalogue cases, part 3: flags. Wrong usage exits 2 naming the flag, before any work.

#include <string>
#include <vector>

#include "catalogue_cases.hpp"

namespace monoscan::catalogue {

namespace {

void usage(std::vector<Case>& out, std::string name, std::string args, std::string message) {
    out.push_back({std::move(name), std::move(args), 2, std::move(message), nullptr});
}

void sim(std::vector<Case>& out) {
    const std::string base = "sim --world lab --out {dir}/o --no-sweep --sheet-frames 0 ";
    const auto s = [&](std::string name, std::string flags, std::string message) {
        usage(out, "sim_" + std::move(name), base + flags, std::move(message));
    };
    // The issue: --frames and --rate were blamed on worlds/lab.yaml with exit 1.
    s("frames_zero", "--frames 0", "--frames: must be in [1, 1e+06], got 0");
    s("frames_negative", "--frames -3", "--frames: must be in [1, 1e+06], got -3");
    s("frames_huge", "--frames 100000000", "--frames: must be in [1, 1e+06], got 100000000");
    s("frames_text", "--frames many", "--frames");
    s("rate_zero", "--rate 0", "--rate: must be in [0, 1000], got 0");
    s("rate_negative", "--rate -5", "--rate: must be in [0, 1000], got -5");
    s("rate_nan", "--rate nan", "--rate: not a finite number: nan");
    s("rate_inf", "--rate inf", "--rate: not a finite number: inf");
    s("rate_huge", "--rate 1e9", "--rate: must be in [0, 1000], got 1e9");
    s("speed_negative", "--speed -1", "--speed: must be in [0, 100], got -1");
    s("size_zero", "--size 0x0", "--size must look like 640x480, each side in [8, 8192] pixels");
    s("size_huge", "--size 100000x100000", "--size must look like 640x480, each side in [8, 8192]");
    s("size_text", "--size big", "--size must look like 640x480");
    s("pitch_100", "--pitch 100", "--pitch: must be in [-90, 90], got 100");
    s("camera_height_zero", "--camera-height 0", "--camera-height: must be in [0, 100], got 0");
    s("camera_height_nan", "--camera-height nan", "--camera-height: not a finite number: nan");
    s("jpeg_101", "--jpeg 101", "--jpeg: must be in [0, 100], got 101");
    s("blur_negative", "--blur -1", "--blur: must be in [0, 100], got -1");
    s("motion_blur_huge", "--motion-blur 1000", "--motion-blur: must be in [0, 64], got 1000");
    s("laser_beams_one", "--laser-beams 1", "--laser-beams: must be in [2, 100000], got 1");
    s("laser_fov_zero", "--laser-fov 0", "--laser-fov: must be in [0, 360], got 0");
    s("sheet_scale_zero", "--sheet-scale 0", "--sheet-scale: must be in [0, 4], got 0");
    s("sheet_frames_huge", "--sheet-frames 5000", "--sheet-frames: must be in [0, 100], got 5000");
    s("trajectory_unknown", "--frames 1 --size 40x30 --trajectory spiral",
      "--trajectory must be waypoints or wander");
    usage(out, "sim_out_empty", "sim --world lab --out ''", "--out: must not be empty");
    usage(out, "sim_no_out", "sim --world lab", "--out is required");
    out.push_back(
        {"sim_world_unknown", "sim --world atlantis --out {dir}/o", 1, "atlantis", nullptr});
}

void spatial(std::vector<Case>& out) {
    const std::string map = "map --log {log} --out {dir}/m ";
    usage(out, "map_resolution_tiny", map + "--resolution 1e-6",
          "--resolution: must be in [0.001, 100], got 1e-6");
    usage(out, "map_resolution_zero", map + "--resolution 0",
          "--resolution: must be in [0.001, 100], got 0");
    usage(out, "map_resolution_nan", map + "--resolution nan",
          "--resolution: not a finite number: nan");
    usage(out, "map_resolution_negative", map + "--resolution -0.05",
          "--resolution: must be in [0.001, 100], got -0.05");
    usage(out, "map_both_sources", map + "--dataset {data} --scans {scans}",
          "give either --log or --dataset (with --scans)");
    usage(out, "map_no_source", "map --out {dir}/m", "give either --log or --dataset");
    usage(out, "map_dataset_without_scans", "map --dataset {data} --out {dir}/m",
          "--dataset needs --scans");
    usage(out, "map_poses_unknown", map + "--poses best", "--poses must be gt or odom");
    usage(out, "map_min_confidence_above_one", map + "--min-confidence 2",
          "--min-confidence: must be in [0, 1], got 2");
    // The issue: "cut_scan: no beam inside the field of view" had no line and an internal name.
    const auto four_beams = [](const fs::path& dir, const Fixture&) {
        write_text(dir / "four.log",
                   "PARAM laser_front_laser_fov 90\nPARAM laser_front_laser_resolution 30\n"
                   "PARAM robot_front_laser_max 8\n"
                   "FLASER 4 2.0 2.1 2.1 2.0 1.0 1.0 0.0 1.0 1.0 0.0 100.0 host 100.0\n");
    };
    out.push_back({"map_fov_keeps_no_beam", "map --log {dir}/four.log --out {dir}/m --fov-deg 0.01",
                   1, "{dir}/four.log:4: scan 0: no beam inside the field of view of --fov-deg",
                   four_beams});
    out.push_back({"localize_fov_keeps_no_beam",
                   "localize --map {map} --log {dir}/four.log --out {dir}/t.csv --fov-deg 0.01", 1,
                   "{dir}/four.log:4: scan 0: no beam inside the field of view of --fov-deg",
                   four_beams});
    usage(out, "map_fov_nan", map + "--fov-deg nan", "--fov-deg: not a finite number: nan");
    usage(out, "map_max_range_negative", map + "--max-range -1",
          "--max-range: must be in [0, 1000], got -1");
    usage(out, "map_frames_bad", map + "--frames 5:2", "--frames: '5:2': selects no frames");

    const std::string loc = "localize --map {map} --log {log} --out {dir}/t.csv ";
    // The issue: 1e8 particles hung; a 1e300 pose was tracked.
    usage(out, "localize_particles_1e8", loc + "--particles 100000000",
          "--particles: must be in [1, 1e+06], got 100000000");
    usage(out, "localize_particles_zero", loc + "--particles 0",
          "--particles: must be in [1, 1e+06], got 0");
    usage(out, "localize_particles_negative", loc + "--particles -5",
          "--particles: must be in [1, 1e+06], got -5");
    usage(out, "localize_beams_zero", loc + "--beams 0", "--beams: must be in [1, 100000], got 0");
    usage(out, "localize_initial_1e300", loc + "--initial 1e300,0,0",
          "--initial: '1e300' is not finite or beyond the limit of +-1e+06");
    usage(out, "localize_initial_nan", loc + "--initial nan,0,0",
          "--initial: 'nan' is not finite or beyond the limit");
    usage(out, "localize_initial_short", loc + "--initial 1,2", "--initial: expected 3");
    usage(out, "localize_initial_text", loc + "--initial a,b,c", "--initial: 'a' is not a number");
    usage(out, "localize_global_and_initial", loc + "--global --initial 1,1,0",
          "--global and --initial exclude each other");
    usage(out, "localize_oversampling_huge", loc + "--global --particles 1000000",
          "global_oversampling x particles: must be at most 2e7");
    usage(out, "localize_sigma_nan", loc + "--sigma-hit nan",
          "--sigma-hit: not a finite number: nan");
    usage(out, "localize_no_source", "localize --map {map} --out {dir}/t.csv", "give either");
    usage(out, "localize_min_confidence_nan", loc + "--min-confidence nan",
          "--min-confidence: not a finite number: nan");

    const std::string plan = "plan --map {map} --out {dir}/p.csv ";
    usage(out, "plan_start_1e300", plan + "--start 1e300,1 --goal 3,3",
          "--start: '1e300,1' is not finite or beyond the limit of +-1e+06 m");
    usage(out, "plan_start_nan", plan + "--start nan,1 --goal 3,3",
          "--start: expected x,y in metres, got 'nan,1'");
    usage(out, "plan_goal_short", plan + "--start 1,1 --goal 3", "--goal");
    usage(out, "plan_radius_negative", plan + "--start 1,1 --goal 3,3 --robot-radius -1",
          "--robot-radius: must be in [0, 100], got -1");
}

void pixellaser(std::vector<Case>& out) {
    const std::string scan = "scan --model {model} --dataset {data} --out {dir}/s ";
    // The issue: --columns 1 failed in the CARMEN writer after the scans were written.
    usage(out, "scan_columns_one", scan + "--columns 1",
          "--columns: must be 'all' or a whole number in [2, 100000], got 1");
    usage(out, "scan_columns_zero", scan + "--columns 0", "--columns: must be 'all'");
    usage(out, "scan_columns_negative", scan + "--columns -4", "--columns: must be 'all'");
    usage(out, "scan_columns_text", scan + "--columns some", "--columns: must be 'all'");
    usage(out, "scan_columns_huge", scan + "--columns 1000000", "--columns: must be 'all'");
    usage(out, "scan_out_empty", "scan --model {model} --dataset {data} --out ''",
          "--out: must not be empty");
    usage(out, "scan_no_model", "scan --dataset {data} --out {dir}/s", "--model is required");
    usage(out, "scan_frames_empty", scan + "--frames 2:2", "--frames: '2:2': selects no frames");
    usage(out, "scan_frames_text", scan + "--frames a:b", "--frames");
    // The issue: demo --columns 0 was refused after 39 s of work.
    usage(out, "demo_columns_zero", "demo --out {dir}/d --columns 0", "--columns: must be 'all'");
    usage(out, "demo_columns_one", "demo --out {dir}/d --columns 1", "--columns: must be 'all'");
    usage(out, "demo_train_frames_zero", "demo --out {dir}/d --train-frames 0",
          "--train-frames: must be in [1, 100000], got 0");
    usage(out, "demo_out_empty", "demo --out ''", "--out: must not be empty");
    const std::string train = "train --dataset {data} --out {dir}/m.yaml ";
    usage(out, "train_neighbors_zero", train + "--neighbors 0",
          "--neighbors: must be in [1, 128], got 0");
    usage(out, "train_threshold_nan", train + "--threshold nan",
          "--threshold: not a finite number: nan");
    usage(out, "train_method_unknown", train + "--method svm", "--method");
    usage(out, "train_hsv_smoothing_two", train + "--hsv-smoothing 2", "--hsv-smoothing");
    usage(out, "train_frames_bad", train + "--frames 9:", "--frames: '9:': selects no frames");
    usage(out, "eval_no_scans", "eval --dataset {data}", "--scans is required");
    usage(out, "eval_frames_bad",
          "eval --dataset {data} --scans {scans} --json {dir}/m.json "
          "--frames 7:9",
          "--frames");
    usage(out, "unknown_command", "teleport", "unknown command 'teleport'");
    usage(out, "unknown_flag", "scan --model {model} --dataset {data} --out {dir}/s --warp",
          "--warp");
    usage(out, "camera_info_cell_zero", "camera-info --camera {camera} --cell 0", "--cell");
    usage(out, "camera_info_step_zero", "camera-info --camera {camera} --step 0", "--step");
}

void travel(std::vector<Case>& out) {
    usage(out, "travel_goal_text", "travel --world lab --goal here",
          "--goal: 'here' is not 2 numbers separated by commas");
    usage(out, "travel_obstacles_no_area", "travel --world lab --goal 3,3 --obstacles 2",
          "--obstacles needs --obstacle-area x0,y0,x1,y1");
}

}  // namespace

std::vector<Case> flag_cases() {
    std::vector<Case> out;
    sim(out);
    spatial(out);
    pixellaser(out);
    travel(out);
    return out;
}

}  // namespace monoscan::catalogue
