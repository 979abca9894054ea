// Catalogue cases, part 2: world files, datasets (dataset.yaml, frames.csv, images, truth),
// scans.jsonl and scan folders of another dataset.

#include <string>
#include <vector>

#include "catalogue_cases.hpp"

namespace monoscan::catalogue {

namespace {

void world(std::vector<Case>& out) {
    const std::string sim =
        "sim --world {dir}/w.yaml --out {dir}/o --frames 1 --size 40x30 --no-sweep "
        "--sheet-frames 0";
    const auto w = [&](std::string name, std::string text, std::string message) {
        out.push_back(
            {std::move(name), sim, 1, "{dir}/w.yaml:" + message,
             [text](const fs::path& dir, const Fixture&) { write_text(dir / "w.yaml", text); }});
    };
    const std::string wall =
        "  - {from: [1, 1], to: [2, 1], height: 2, thickness: 0.1, "
        "material: wall}\n";
    const auto with_wall = [&](const std::string& from, const std::string& to) {
        return world_yaml(replace_first(wall, from, to));
    };
    const std::string limit = "(within +-500 m of the origin, the world limit)";
    // The issue's accepted 1e9 m wall.
    w("world_wall_1e9", with_wall("to: [2, 1]", "to: [1e9, 1]"),
      "11: walls[4]: end points must be finite " + limit);
    w("world_wall_nan", with_wall("to: [2, 1]", "to: [.nan, 1]"),
      "11: walls[4]: to must be finite");
    w("world_wall_inf", with_wall("from: [1, 1]", "from: [1, .inf]"),
      "11: walls[4]: from must be finite");
    w("world_wall_100km", with_wall("to: [2, 1]", "to: [100000, 1]"),
      "11: walls[4]: end points must be finite " + limit);
    w("world_wall_height_huge", with_wall("height: 2", "height: 1e6"),
      "11: walls[4]: height must be at most 1000 m (the world limit)");
    w("world_wall_height_nan", with_wall("height: 2", "height: .nan"),
      "11: walls[4]: height must be finite");
    w("world_wall_text", with_wall("height: 2", "height: tall"),
      "11: walls[4]: height must be a number");
    w("world_wall_degenerate", with_wall("to: [2, 1]", "to: [1, 1]"),
      "11: walls[4]: degenerate wall");
    w("world_wall_unknown_material", with_wall("material: wall", "material: cheese"),
      "11: walls[4]: unknown material 'cheese'");
    w("world_wall_unknown_key", with_wall("height: 2", "height: 2, colour: 1"),
      "11: walls[4]: unknown key 'colour'");
    w("world_box_huge",
      world_yaml("", "boxes:\n  - {center: [2, 2], size: [5000, 1], height: 1, material: wall}\n"),
      "13: boxes[0]: sizes, height and z_min must be at most 1000 m (the world limit)");
    w("world_box_far",
      world_yaml("", "boxes:\n  - {center: [2e6, 2], size: [1, 1], height: 1, material: wall}\n"),
      "13: boxes[0]: centre and yaw must be finite " + limit);
    w("world_cylinder_nan",
      world_yaml("",
                 "cylinders:\n  - {center: [2, 2], radius: .nan, height: 1, "
                 "material: wall}\n"),
      "13: cylinders[0]: radius must be finite");
    w("world_start_far", replace_first(world_yaml(), "pose: [1, 1.5, 0]", "pose: [1e9, 1.5, 0]"),
      "11: start: must be finite " + limit);
    w("world_start_nan", replace_first(world_yaml(), "pose: [1, 1.5, 0]", "pose: [1, .nan, 0]"),
      "11: start: pose must be finite");
    w("world_waypoint_far", world_yaml("", "waypoints: [[1, 1], [1e7, 2]]\n"),
      "12: waypoints[1]: must be finite " + limit);
    w("world_light_nan",
      world_yaml("", "lights:\n  points:\n    - {position: [1, 1, .nan], intensity: 1}\n"),
      "14: points[0]: position must be finite");
    w("world_unknown_top_key", world_yaml("", "gravity: 9.81\n"),
      "12: world: unknown key 'gravity'");
    w("world_not_yaml", "name: [unclosed\n", "");
    w("world_empty", "", "");
    out.push_back({"world_missing", "sim --world {dir}/none.yaml --out {dir}/o", 1,
                   "{dir}/none.yaml", nullptr});
}

void dataset(std::vector<Case>& out) {
    const std::string scan = "scan --model {model} --dataset {dir}/ds --columns 8 --out {dir}/s";
    const auto ds = [&](std::string name, std::string file, std::string from, std::string to,
                        std::string message, std::string args = "") {
        out.push_back({std::move(name), args.empty() ? scan : args, 1, "{dir}/ds/" + message,
                       [file, from, to](const fs::path& dir, const Fixture& f) {
                           edited_dataset(dir, f, file, from, to);
                       }});
    };
    ds("dataset_range_max_nan", "dataset.yaml", "range_max_m: 5", "range_max_m: .nan",
       "dataset.yaml:");
    ds("dataset_range_max_zero", "dataset.yaml", "range_max_m: 5", "range_max_m: 0",
       "dataset.yaml:");
    ds("dataset_depth_scale_inf", "dataset.yaml", "depth_scale_m: 0.001", "depth_scale_m: .inf",
       "dataset.yaml:");
    ds("dataset_width_zero", "dataset.yaml", "image_width: 160", "image_width: 0", "dataset.yaml:");
    ds("dataset_pitch_100", "dataset.yaml", "mount_pitch_deg: ", "mount_pitch_deg: 100 #",
       "dataset.yaml:");
    ds("dataset_height_nan", "dataset.yaml", "mount_height_m: ", "mount_height_m: .nan #",
       "dataset.yaml:");
    ds("dataset_unknown_key", "dataset.yaml",
       "range_max_m:", "range_max: 5\nrange_max_m:", "dataset.yaml:");
    ds("dataset_version", "dataset.yaml", "version: 1", "version: 2", "dataset.yaml:");
    ds("dataset_format", "dataset.yaml", "format: monoscan-dataset", "format: other",
       "dataset.yaml:");
    ds("frames_stamp_nan", "frames.csv", "\n1,", "\n1,nan#", "frames.csv:3: stamp");
    ds("frames_stamp_text", "frames.csv", "\n1,", "\n1,noon#", "frames.csv:3: stamp");
    ds("frames_gt_1e300", "frames.csv", ",1.2,4,", ",1e300,4,",
       "frames.csv:2: gt_x: 1e300 m is beyond the position limit of +-1e+06 m");
    ds("frames_index_order", "frames.csv", "\n2,", "\n7,", "frames.csv:4:");
    ds("frames_truncated", "frames.csv", "images/000002.png", "images/000002.png\n", "frames.csv:");
    ds("frames_image_missing", "frames.csv", "images/000002.png", "images/none.png",
       "frames.csv:4:");
    ds("frames_header", "frames.csv", "index,stamp", "idx,stamp", "frames.csv:1:");
    ds("image_not_image", "images/000001.png", "", "not a picture\n",
       "images/000001.png: not an image file (expected PNG, JPEG, BMP, TIFF or PNM)");
    ds("truth_nan", "truth/000000.csv", "\n", "\nnan,nan,\n",
       "truth/000000.csv:", "eval --dataset {dir}/ds --scans {scans} --json {dir}/m.json");
    // A PNG cut short inside its pixel data (its header is whole).
    out.push_back({"image_truncated_png", scan, 1,
                   "{dir}/ds/images/000001.png: truncated PNG file (a chunk runs past the end)",
                   [](const fs::path& dir, const Fixture& f) {
                       edited_dataset(dir, f, "frames.csv", "", "");
                       const fs::path p = dir / "ds/images/000001.png";
                       fs::resize_file(p, fs::file_size(p) / 2);
                   }});
}

void scans(std::vector<Case>& out) {
    const auto js = [&](std::string name, std::string from, std::string to, std::string message,
                        std::string args) {
        out.push_back({std::move(name), std::move(args), 1, "{dir}/s/" + message,
                       [from, to](const fs::path& dir, const Fixture& f) {
                           fs::copy(f.root / "scans", dir / "s", fs::copy_options::recursive);
                           edited_copy(dir, Fixture{dir}, "s/scans.jsonl", "s/scans.jsonl", from,
                                       to);
                       }});
    };
    const std::string eval = "eval --dataset {data} --scans {dir}/s --json {dir}/m.json";
    const std::string map = "map --dataset {data} --scans {dir}/s --out {dir}/m";
    js("scans_not_json", "{", "{{", "scans.jsonl:1:", eval);
    js("scans_frame_out_of_range", "\"frame\":1", "\"frame\":99",
       "scans.jsonl:2: scan of frame 99 is not in", eval);
    js("scans_stamp_other", "\"stamp\":", "\"stamp\":7", "scans.jsonl:1:", eval);
    js("scans_range_text", "\"ranges\":[", "\"ranges\":[\"far\",", "scans.jsonl:1:", eval);
    js("scans_map_not_json", "{", "{{", "scans.jsonl:1:", map);
    js("scans_map_frame_out_of_range", "\"frame\":1", "\"frame\":99", "scans.jsonl:2:", map);
    out.push_back({"scans_missing", "eval --dataset {data} --scans {dir}/none --json {dir}/m.json",
                   1, "{dir}/none/scans.jsonl", nullptr});
    // The issue's eval of one dataset's scans against another (both stamped 0, 1, 2 s).
    out.push_back({"scans_of_another_dataset",
                   "eval --dataset {other} --scans {scans} --json {dir}/m.json", 1,
                   "{scans}/scans.carmen:", nullptr});
    out.push_back({"scans_of_another_dataset_map",
                   "map --dataset {other} --scans {scans} --out {dir}/m", 1,
                   "{scans}/scans.carmen:", nullptr});
}

}  // namespace

std::vector<Case> file_cases2() {
    std::vector<Case> out;
    world(out);
    dataset(out);
    scans(out);
    return out;
}

}  // namespace monoscan::catalogue
