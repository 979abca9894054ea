// `monoscan sim`: render a ground-truth dataset from a simulated world (docs/sim.md)

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/carmen.hpp"
#include "io/dataset.hpp"
#include "io/progress.hpp"
#include "io/staged_dataset.hpp"
#include "io/world_yaml.hpp"
#include "sim/builtin_worlds.hpp"
#include "sim/contact_sheet.hpp"
#include "sim/random.hpp"
#include "sim/renderer.hpp"
#include "sim/rgbd_ir.hpp"
#include "sim/sensors.hpp"
#include "sim/trajectory.hpp"

namespace monoscan::cli {

namespace {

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

/// Binary little-endian PLY with float x, y, z (robot frame, metres): docs/sim.md.
std::string ply_bytes(const std::vector<Eigen::Vector3f>& points) {
    std::string out =
        "ply\nformat binary_little_endian 1.0\ncomment monoscan sim 3-D sweep, "
        "robot frame, metres\nelement vertex " +
        std::to_string(points.size()) +
        "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (const auto& p : points)
        for (int k = 0; k < 3; ++k) {
            const auto bits = std::bit_cast<std::uint32_t>(p[k]);
            for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((bits >> (8 * b)) & 0xff));
        }
    return out;
}

void run_sim(const SimOptions& o, bool quiet) {
    sim::World world = io::load_world(o.world);
    const std::string source =
        sim::builtin_world_yaml(o.world) ? "worlds/" + o.world + ".yaml" : o.world;
    if (o.frames < 1)
        throw Error(source, 0, "frames: must be at least 1 (got " + std::to_string(o.frames) + ")");

    // Command-line overrides of the world's camera and render settings.
    CameraModel& cam = world.camera;
    if (!o.size.empty()) {
        int w = 0, h = 0;
        char x = 0;
        std::istringstream in(o.size);
        if (!(in >> w >> x >> h) || x != 'x' || w < 8 || h < 8 || w > 8192 || h > 8192)
            throw UsageError("--size must look like 640x480, each side in [8, 8192] pixels");
        const double s = static_cast<double>(w) / cam.width;
        cam.fx *= s;
        cam.fy *= static_cast<double>(h) / cam.height;
        cam.cx = (cam.cx + 0.5) * s - 0.5;
        cam.cy = (cam.cy + 0.5) * static_cast<double>(h) / cam.height - 0.5;
        cam.width = w;
        cam.height = h;
    }
    if (o.camera_height_m) cam.mounting.height_m = *o.camera_height_m;
    if (o.pitch_deg) cam.mounting.pitch_rad = *o.pitch_deg * std::numbers::pi / 180.0;
    sim::RenderConfig& rc = world.render;
    if (o.no_shadows) rc.shadows = false;
    if (o.no_noise) rc.noise_read = rc.noise_shot = 0.0;
    if (o.no_vignetting) rc.vignetting = 0.0;
    if (o.no_auto_exposure) rc.auto_exposure = false;
    if (o.motion_blur >= 0) rc.motion_blur_samples = o.motion_blur;
    if (o.shutter_s >= 0.0) rc.shutter_s = o.shutter_s;
    if (o.jpeg >= 0) rc.jpeg_quality = o.jpeg;
    if (o.blur >= 0.0) rc.blur_sigma_px = o.blur;
    if (o.omni && !rc.omni) {
        // The default ring scaled to the image: the mirror rim just inside the shorter side.
        sim::OmniProjection p;
        const double scale = std::min(cam.width, cam.height) / 480.0;
        p.inner_radius_px *= scale;
        p.outer_radius_px *= scale;
        rc.omni = p;
    }
    if (auto problem = sim::find_world_problem(world))
        throw Error(source, 0, problem->item + ": " + problem->message);

    sim::LaserConfig laser;
    laser.beams = o.laser_beams;
    laser.fov_deg = o.laser_fov_deg;
    try {
        laser.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    sim::TrajectoryConfig tc;
    tc.rate_hz = o.rate_hz;
    tc.speed_mps = o.speed_mps;
    const std::string kind = o.trajectory.empty()
                                 ? (world.waypoints.size() >= 2 ? "waypoints" : "wander")
                                 : o.trajectory;

    const sim::Renderer renderer(world, cam, rc);
    std::vector<Pose2> poses;
    try {
        if (kind == "waypoints") {
            if (world.waypoints.size() < 2)
                throw Error(source, 0, "waypoints: --trajectory waypoints needs at least two");
            poses = sim::waypoint_trajectory(world.waypoints, tc, o.frames);
        } else if (kind == "wander") {
            poses = sim::wander_trajectory(renderer.scene(), world.start, tc, o.frames, o.seed);
        } else {
            throw UsageError("--trajectory must be waypoints or wander");
        }
    } catch (const std::invalid_argument& e) {
        throw Error(source, 0, std::string("start/waypoints: ") + e.what());
    }

    io::StagedDataset staged(o.out);  // the files go into place only when all are written
    const std::filesystem::path& out = staged.path();
    io::Dataset dataset;
    dataset.root = out;
    dataset.info.name = world.name;
    dataset.info.source = "sim:" + world.name + " seed " + std::to_string(o.seed) + " " + kind;
    dataset.info.camera = cam;
    dataset.info.range_min_m = 0.0;
    dataset.info.range_max_m = rc.range_max_m;
    dataset.info.depth_scale_m = 0.001;
    dataset.info.laser_log = "laser.carmen";
    dataset.info.omni = renderer.omni_ring();
    std::optional<cv::Rect> colour_fov;  // RGB-D + IR worlds: the colour camera's smaller view
    if (world.rgbd_ir) {
        colour_fov = sim::colour_fov(*world.rgbd_ir, cv::Size(cam.width, cam.height));
        dataset.info.colour_fov = {colour_fov->x, colour_fov->y, colour_fov->width,
                                   colour_fov->height};
        for (std::size_t m = 0; m < world.materials.size(); ++m) {
            const sim::Material& mat = world.materials[m];
            dataset.info.materials.push_back(
                {static_cast<int>(m) + 1, mat.name,
                 world.is_floor_material(static_cast<int>(m)) || mat.vegetation, mat.vegetation});
        }
    }
    io::CarmenLog log;
    std::vector<Pose2> odom_poses;  // ODOM lines, with their velocities, once all are known
    std::vector<double> odom_stamps;
    sim::Odometry odometry;
    sim::Rng odom_rng(sim::mix64(o.seed ^ 0x0d0du));
    const sim::SweepConfig sweep;
    std::vector<sim::RenderedFrame> sheet;
    std::vector<std::string> sheet_captions;  // "frame i, stamp t s" per tile
    const int n_sheet = std::min(o.sheet_frames, o.frames);
    io::Progress progress("sim " + world.name, static_cast<std::size_t>(o.frames), quiet);
    for (int i = 0; i < o.frames; ++i) {
        const std::uint64_t frame_seed =
            sim::mix64(o.seed * 1000003ull + static_cast<std::uint64_t>(i));
        const double stamp = i / o.rate_hz;
        const Pose2& pose = poses[static_cast<std::size_t>(i)];
        Pose2 shutter_open = pose;
        if (i > 0) {  // the pose one shutter time earlier, on the way from the last frame
            const Pose2& prev = poses[static_cast<std::size_t>(i - 1)];
            const double f = std::min(1.0, rc.shutter_s * o.rate_hz);
            shutter_open = Pose2(pose.x + f * (prev.x - pose.x), pose.y + f * (prev.y - pose.y),
                                 pose.theta + f * normalize_angle(prev.theta - pose.theta));
        }
        sim::RenderedFrame frame = renderer.render(pose, stamp, frame_seed, &shutter_open);

        io::FrameRecord rec;
        rec.index = i;
        rec.stamp = stamp;
        rec.image = "images/" + io::frame_file_name(i, ".png");
        rec.mask = "masks/" + io::frame_file_name(i, ".png");
        rec.depth = "depth/" + io::frame_file_name(i, ".png");
        rec.truth = "truth/" + io::frame_file_name(i, ".csv");
        if (colour_fov) {  // infrared, materials and the depth with the fan blowing
            sim::black_outside(frame.image, *colour_fov);
            rec.infrared = "infrared/" + io::frame_file_name(i, ".png");
            rec.material = "material/" + io::frame_file_name(i, ".png");
            rec.depth_fan = "depth_fan/" + io::frame_file_name(i, ".png");
            io::write_image_atomic(out / rec.infrared, frame.infrared);
            io::write_image_atomic(out / rec.material, frame.material);
            io::write_image_atomic(out / rec.depth_fan,
                                   sim::fan_depth(frame.depth_mm, frame.material, world,
                                                  *world.rgbd_ir, sim::mix64(frame_seed ^ 0xfa9u)));
        }
        io::write_image_atomic(out / rec.image, frame.image);
        const cv::Mat mask(frame.mask.height, frame.mask.width, CV_8UC1, frame.mask.data.data());
        io::write_image_atomic(out / rec.mask, mask);
        io::write_image_atomic(out / rec.depth, frame.depth_mm);
        io::write_column_truth(out / rec.truth,
                               {frame.boundary_row, frame.floor_range_m, frame.thin_leg});
        if (!o.no_sweep) {
            sim::Rng sweep_rng(frame_seed ^ 3u);
            io::write_file_atomic(
                out / "sweeps" / io::frame_file_name(i, ".ply"),
                ply_bytes(sim::simulate_sweep(renderer.scene(), pose, sweep, sweep_rng)));
        }
        const Pose2 odom = odometry.update(pose, odom_rng);
        rec.odom = odom;
        rec.gt_pose = pose;
        dataset.frames.push_back(rec);

        sim::Rng laser_rng(frame_seed ^ 2u);
        io::CarmenLaser scan;
        scan.scan = sim::simulate_laser(renderer.scene(), pose, laser, laser_rng);
        scan.scan.stamp = stamp;
        scan.laser_pose = odom;
        scan.robot_pose = odom;
        scan.host = "monoscan-sim";
        scan.logger_timestamp = stamp;
        log.lasers.push_back(std::move(scan));
        odom_poses.push_back(odom);
        odom_stamps.push_back(stamp);

        if (n_sheet > 0 && static_cast<int>(sheet.size()) < n_sheet &&
            i == (static_cast<int>(sheet.size()) * (o.frames - 1)) / std::max(1, n_sheet - 1)) {
            char caption[64];
            std::snprintf(caption, sizeof caption, "frame %d, stamp %.3f s", i, stamp);
            sheet_captions.emplace_back(caption);
            sheet.push_back(std::move(frame));
        }
        progress.tick();
    }
    log.odometry = io::carmen_odometry(odom_poses, odom_stamps, "monoscan-sim");
    if (!log.lasers.empty())
        if (const std::string w = io::gmapping_beam_count_warning(log.lasers.front().scan);
            !w.empty())
            std::cerr << "warning: laser.carmen: " << w << "\n";
    io::write_carmen(out / "laser.carmen", log);
    io::write_dataset(dataset);
    if (!sheet.empty()) {
        const auto path = o.contact_sheet.empty() ? out / "contact_sheet.png" : o.contact_sheet;
        // Maximum PNG compression: contact sheets go into docs, where size matters.
        const cv::Mat image =
            sim::contact_sheet(sheet, 2, o.sheet_scale, true, renderer.omni_ring(), sheet_captions);
        io::write_atomic_with(path, [&](const std::filesystem::path& tmp) {
            if (!cv::imwrite(tmp.string(), image, {cv::IMWRITE_PNG_COMPRESSION, 9}))
                throw Error(path.string(), 0, "cannot write the contact sheet");
        });
    }
    progress.finish();
    staged.commit();
}

}  // namespace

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
