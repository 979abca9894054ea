// Catalogue cases, part 1: CARMEN logs, map_server maps, model files, camera files.

#include <string>
#include <vector>

#include "catalogue_cases.hpp"

namespace monoscan::catalogue {

namespace {

// A case whose bad input is one text file `file` in the case's folder.
Case text_case(std::string name, std::string file, std::string text, std::string args, int code,
               std::string message) {
    return {std::move(name), std::move(args), code, std::move(message),
            [file, text](const fs::path& dir, const Fixture&) { write_text(dir / file, text); }};
}

void carmen(std::vector<Case>& out) {
    const std::string map = "map --log {dir}/bad.log --out {dir}/out/m";
    const auto log = [&](std::string name, std::string text, std::string message) {
        out.push_back(text_case(std::move(name), "bad.log", std::move(text), map, 1,
                                "{dir}/bad.log:" + message));
    };
    // The issue's crash (1e10), 16 GB (1e6) and 336 MB PGM (1e5): refused before allocating.
    log("carmen_pose_1e10", room_log("1e10 1.0 0.0 1.4 1.0 0.0"),
        "7: FLASER x: 1e10 m is beyond the position limit of +-1e+06 m");
    log("carmen_pose_1e6", room_log("1e6 1.0 0.0 1.4 1.0 0.0"),
        "7: scan 2: the map would span 1e+06 x ");
    log("carmen_pose_1e5", room_log("1e5 1.0 0.0 1.4 1.0 0.0"),
        "7: scan 2: the map would span 1e+05 x ");
    log("carmen_pose_y_1e5", room_log("1.4 -1e5 0.0 1.4 1.0 0.0"),
        "7: scan 2: the map would span ");
    log("carmen_pose_nan", room_log("nan 1.0 0.0 1.4 1.0 0.0"), "7: FLASER x: NaN is not allowed");
    log("carmen_pose_inf", room_log("1.4 inf 0.0 1.4 1.0 0.0"),
        "7: FLASER y: infinite value is not allowed");
    log("carmen_theta_nan", room_log("1.4 1.0 nan 1.4 1.0 0.0"),
        "7: FLASER theta: NaN is not allowed");
    log("carmen_odom_1e300", room_log("1.4 1.0 0.0 1e300 1.0 0.0"),
        "7: FLASER odom_x: 1e300 m is beyond the position limit");
    log("carmen_pose_text", room_log("abc 1.0 0.0 1.4 1.0 0.0"),
        "7: FLASER x: expected a number, got 'abc'");
    log("carmen_reading_negative", room_log("1.4 1.0 0.0 1.4 1.0 0.0", "5 2.0 -2.1 2.2 2.1 2.0"),
        "7: FLASER reading 1: negative range");
    log("carmen_reading_nan", room_log("1.4 1.0 0.0 1.4 1.0 0.0", "5 2.0 nan 2.2 2.1 2.0"),
        "7: FLASER reading 1: NaN is not allowed");
    log("carmen_beam_count_high", room_log("1.4 1.0 0.0 1.4 1.0 0.0", "7 2.0 2.1 2.2 2.1 2.0"),
        "7: wrong beam count: 7 readings do not fit the PARAM field of view 90 deg");
    log("carmen_beam_count_huge", room_log("1.4 1.0 0.0 1.4 1.0 0.0", "99999999 2.0"),
        "7: FLASER beam count: impossible count 99999999");
    log("carmen_beam_count_negative", room_log("1.4 1.0 0.0 1.4 1.0 0.0", "-5 2.0"),
        "7: FLASER beam count: impossible count -5");
    log("carmen_beam_count_fraction", room_log("1.4 1.0 0.0 1.4 1.0 0.0", "2.5 2.0"),
        "7: FLASER beam count");
    log("carmen_truncated_line", room_log("1.4 1.0"), "7: FLASER: expected 16 fields");
    log("carmen_max_range_nan", room_log("1.4 1.0 0.0 1.4 1.0 0.0", "5 2.0 2.1 2.2 2.1 2.0", "nan"),
        "4: PARAM robot_front_laser_max: NaN is not allowed");
    log("carmen_max_range_huge",
        room_log("1.4 1.0 0.0 1.4 1.0 0.0", "5 2.0 2.1 2.2 2.1 2.0", "1e300"),
        "5: maximum range 1e+300 m (PARAM robot_front_laser_max) is not in (0, 10000] m");
    log("carmen_no_laser", "PARAM robot_front_laser_max 8\nODOM 1 2 0 0 0 0 1 h 1\n",
        " no front laser scans in the log");
    log("carmen_empty", "", " no front laser scans in the log");
    log("carmen_binary", std::string("\x01\x02\x03 FLASER \xff\xfe", 13),
        " no front laser scans in the log");
    log("carmen_robotlaser_pose_1e10",
        "ROBOTLASER1 0 -0.5 1.0 0.25 30 0.01 0 5 1 2 3 4 5 0 1e10 0 0 0 0 0 0 0 0 0 0 1.0 h 1.0\n",
        "1: ROBOTLASER1 laser_x: 1e10 m is beyond the position limit");
    out.push_back(text_case("carmen_gzip_truncated", "bad.log.gz",
                            std::string("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03\x0b\xc9", 12),
                            "map --log {dir}/bad.log.gz --out {dir}/out/m", 1, "{dir}/bad.log.gz"));
    out.push_back({"carmen_missing", "map --log {dir}/none.log --out {dir}/out/m", 1,
                   "{dir}/none.log", nullptr});
    // localize reads the same logs: the issue's 1e300 pose.
    out.push_back(text_case("localize_log_pose_1e300", "bad.log",
                            room_log("1e300 1.0 0.0 1.4 1.0 0.0"),
                            "localize --map {map} --log {dir}/bad.log --out {dir}/t.csv", 1,
                            "{dir}/bad.log:7: FLASER x: 1e300 m is beyond the position limit"));
}

void map_server(std::vector<Case>& out) {
    const std::string plan = "plan --map {dir}/map.yaml --start 1,1 --goal 3,3 --out {dir}/p.csv";
    const auto map = [&](std::string name, std::string yaml, std::string message) {
        out.push_back({std::move(name), plan, 1, "{dir}/map.yaml" + message,
                       [yaml](const fs::path& dir, const Fixture& f) {
                           write_text(dir / "map.yaml", yaml);
                           fs::copy_file(f.root / "map.pgm", dir / "map.pgm");
                       }});
    };
    map("mapfile_resolution_nan", map_yaml(".nan"), ":2: resolution: NaN is not allowed");
    map("mapfile_resolution_inf", map_yaml(".inf"),
        ":2: resolution: infinite value is not allowed");
    map("mapfile_resolution_zero", map_yaml("0"), ":2: resolution: must be positive");
    map("mapfile_resolution_negative", map_yaml("-0.1"), ":2: resolution: must be positive");
    map("mapfile_resolution_text", map_yaml("fine"), ":2: resolution: expected a number");
    map("mapfile_origin_nan", map_yaml("0.1", "[.nan, 0, 0]"), ":3: origin: NaN is not allowed");
    map("mapfile_origin_1e300", map_yaml("0.1", "[1e300, 0, 0]"),
        ":3: origin: 1e+300 m is beyond the position limit");
    map("mapfile_origin_short", map_yaml("0.1", "[0, 0]"), ":3: origin: expected [x, y, yaw]");
    map("mapfile_origin_scalar", map_yaml("0.1", "7"), ":3: origin: expected a list");
    map("mapfile_thresholds_swapped",
        "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.1\n"
        "free_thresh: 0.9\n",
        ":6: free_thresh/occupied_thresh: need 0 <= free_thresh < occupied_thresh <= 1");
    map("mapfile_negate_two",
        "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 2\noccupied_thresh: 0.65\n"
        "free_thresh: 0.196\n",
        ":4: negate");
    map("mapfile_unknown_key", map_yaml("0.1", "[0, 0, 0]", "resolutoin: 0.1\n"),
        ":7: unknown key 'resolutoin'");
    map("mapfile_missing_resolution", "image: map.pgm\norigin: [0, 0, 0]\n",
        ": missing 'resolution'");
    map("mapfile_not_yaml", "image: [unclosed\n", ":");
    map("mapfile_image_missing", "image: none.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n",
        ":1: image file not found");
    const auto pgm = [&](std::string name, std::string bytes, std::string message) {
        out.push_back({std::move(name), plan, 1, "{dir}/map.pgm" + message,
                       [bytes](const fs::path& dir, const Fixture&) {
                           write_text(dir / "map.yaml", map_yaml());
                           write_text(dir / "map.pgm", bytes);
                       }});
    };
    pgm("mapfile_pgm_truncated", "P5\n40 40\n255\n" + std::string(100, '\xfe'),
        ": PGM: truncated pixel data (100 of 1600 bytes)");
    pgm("mapfile_pgm_huge_header", "P5\n100000 100000\n255\n\xfe\xfe",
        ": PGM: 100000 x 100000 cells, more than the map limit of 1e8 cells");
    pgm("mapfile_pgm_impossible_size", "P5\n0 40\n255\n", ": PGM: impossible size");
    pgm("mapfile_pgm_16bit", "P5\n2 2\n65535\n\0\0\0\0\0\0\0\0", ": PGM: expected 8-bit pixels");
    pgm("mapfile_pgm_bad_header", "P5\nforty 40\n255\n", ": PGM: truncated or malformed header");
    pgm("mapfile_pgm_not_an_image", "this is not an image\n",
        ": not an image file (expected PNG, JPEG, BMP, TIFF or PNM)");
    pgm("mapfile_pgm_empty", "", ": empty file, not an image");
    pgm("mapfile_png_truncated", std::string("\x89PNG\r\n\x1a\n\0\0", 10),
        ": truncated PNG file (no image header)");
    pgm("mapfile_png_huge",
        std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\x00\x01\x00\x00\x00\x01\x00\x00", 24),
        ": PNG of 65536x65536 pixels; the image limit is 16384 pixels a side");
    out.push_back(text_case("localize_map_resolution_nan", "map.yaml", map_yaml(".nan"),
                            "localize --map {dir}/map.yaml --log {log} --out {dir}/t.csv", 1,
                            "{dir}/map.yaml:2: resolution: NaN is not allowed"));
}

void model(std::vector<Case>& out) {
    const std::string scan = "scan --model {dir}/m.yaml --dataset {data} --columns 8 --out {dir}/s";
    const auto edit = [&](std::string name, std::string from, std::string to, std::string message) {
        out.push_back({std::move(name), scan, 1, "{dir}/m.yaml:" + message,
                       [from, to](const fs::path& dir, const Fixture& f) {
                           edited_copy(dir, f, "model.yaml", "m.yaml", from, to);
                       }});
    };
    // The issue's worst: a NaN mean made every beam "inf", all free.
    edit("model_mean_nan", "mean: [", "mean: [.nan, ",
         "41: standardization.mean holds a non-finite value");
    edit("model_mean_inf", "mean: [", "mean: [-.inf, ",
         "41: standardization.mean holds a non-finite value");
    edit("model_scale_nan", "scale: [", "scale: [.nan, ",
         "42: standardization.scale holds a non-finite value");
    edit("model_mean_text", "mean: [", "mean: [abc, ", "41: bad value for standardization.mean");
    edit("model_version", "version: 2", "version: 99",
         "2: model file version 99 is not supported (expected 1 to 2)");
    edit("model_format", "format: monoscan-model", "format: other", "1: format is 'other'");
    edit("model_unknown_key", "format: monoscan-model", "format: monoscan-model\ncolour: red",
         "2: unknown key 'colour'");
    edit("model_setting_nan", "knn.threshold: ", "knn.threshold: nan #",
         "19: knn.threshold: NaN is not allowed");
    edit("model_setting_inf", "knn.threshold: ", "knn.threshold: inf #",
         "19: knn.threshold: infinite value is not allowed");
    edit("model_setting_text", "knn.neighbors: ", "knn.neighbors: many #",
         "18: knn.neighbors: expected an integer, got 'many'");
    edit("model_setting_unknown", "settings:\n", "settings:\n  warp.speed: 9\n",
         "6: unknown setting 'warp.speed'");
    edit("model_count_wrong", "    count: ", "    count: 1", "50: samples.traversable holds");
    edit("model_data_not_base64", "data: ", "data: $", "50: samples.traversable.data: not base64");
    const auto file = [&](std::string name, std::string text, std::string message) {
        out.push_back(text_case(std::move(name), "m.yaml", std::move(text), scan, 1,
                                "{dir}/m.yaml:" + message));
    };
    file("model_empty", "", " not a monoscan model file");
    file("model_not_yaml", "format: [\n", "");
    file("model_list", "- 1\n- 2\n", " not a monoscan model file");
    out.push_back({"model_missing", scan, 1, "{dir}/m.yaml: no such model file", nullptr});
    out.push_back(
        {"model_truncated", scan, 1, "{dir}/m.yaml", [](const fs::path& dir, const Fixture& f) {
             edited_copy(dir, f, "model.yaml", "m.yaml", "", "");
             const fs::path p = dir / "m.yaml";
             fs::resize_file(p, fs::file_size(p) / 2);
         }});
}

void camera(std::vector<Case>& out) {
    const auto cv = [&](std::string name, std::string text, std::string message) {
        out.push_back(text_case(std::move(name), "c.yml", std::move(text),
                                "camera-info --camera {dir}/c.yml", 1, "{dir}/c.yml:" + message));
    };
    cv("camera_fx_nan", camera_opencv(".nan"), "9: camera_matrix.data: NaN is not allowed");
    cv("camera_fx_inf", camera_opencv(".inf"),
       "9: camera_matrix.data: infinite value is not allowed");
    cv("camera_fx_zero", camera_opencv("0."), "5: camera: fx must be a positive number");
    cv("camera_skew", camera_opencv("200., 5."),
       "9: camera_matrix: rows x cols (3 x 3) does not match the 10 numbers of data");
    cv("camera_width_zero", replace_first(camera_opencv(), "image_width: 160", "image_width: 0"),
       "3: image_width: expected a positive whole number of pixels");
    cv("camera_width_huge",
       replace_first(camera_opencv(), "image_width: 160", "image_width: 10000000"),
       "3: image_width: expected a positive whole number of pixels");
    cv("camera_height_mount_nan", camera_opencv("200.", "mount_roll_deg: .nan\n"),
       "17: mount_roll_deg: NaN is not allowed");
    cv("camera_unknown_key", camera_opencv("200.", "focal: 3\n"), "17: unknown key 'focal'");
    cv("camera_missing_matrix", "%YAML:1.0\n---\nimage_width: 160\nimage_height: 120\n",
       " missing camera_matrix");
    cv("camera_not_opencv", "%YAML:1.0\n---\nimage_width: [unclosed\n", "");
    const auto ros = [&](std::string name, std::string text, std::string message) {
        out.push_back(text_case(std::move(name), "r.yaml", std::move(text),
                                "camera-info --camera {dir}/r.yaml", 1, "{dir}/r.yaml:" + message));
    };
    ros("ros_fx_nan", camera_ros(".nan, 0, 80, 0, 200, 60, 0, 0, 1"),
        "7: camera_matrix.data: NaN is not allowed");
    ros("ros_fx_inf", camera_ros(".inf, 0, 80, 0, 200, 60, 0, 0, 1"),
        "7: camera_matrix.data: infinite value is not allowed");
    ros("ros_rows_mismatch", camera_ros("200, 0, 80, 0, 200, 60"),
        "7: camera_matrix: rows x cols (3 x 3) does not match the 6 numbers of data");
    ros("ros_fisheye",
        replace_first(camera_ros(), "distortion_model: plumb_bob", "distortion_model: equidistant"),
        "8: distortion_model 'equidistant' is not supported");
    ros("ros_unknown_key", camera_ros("200, 0, 80, 0, 200, 60, 0, 0, 1", "binning_x: 0\n"),
        "22: unknown key 'binning_x'");
    ros("ros_duplicate_key", camera_ros("200, 0, 80, 0, 200, 60, 0, 0, 1", "image_width: 320\n"),
        "22: duplicate key 'image_width'");
    ros("ros_width_text", replace_first(camera_ros(), "image_width: 160", "image_width: wide"),
        "1: image_width: expected a number, got 'wide'");
    ros("ros_not_yaml", "image_width: [160\n", "");
    ros("ros_list", "- 1\n- 2\n", "1: expected a mapping of keys at the top level");
    ros("ros_missing_size", "camera_name: x\n", " missing image_width or image_height");
    out.push_back(
        {"camera_missing", "camera-info --camera {dir}/none.yml", 1, "{dir}/none.yml", nullptr});
}

}  // namespace

std::string replace_first(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

std::vector<Case> file_cases() {
    std::vector<Case> out;
    carmen(out);
    map_server(out);
    model(out);
    camera(out);
    return out;
}

}  // namespace monoscan::catalogue
