#include "sim_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "commands.hpp"
#include "core/camera_model.hpp"
#include "core/error.hpp"
#include "core/pose2.hpp"
#include "io/atomic_file.hpp"
#include "io/carmen.hpp"
#include "io/dataset.hpp"
#include "io/ply_points.hpp"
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
            // Binary little-endian PLY, robot frame, metres: docs/sim.md.
            io::write_ply_points(out / "sweeps" / io::frame_file_name(i, ".ply"),
                                 sim::simulate_sweep(renderer.scene(), pose, sweep, sweep_rng),
                                 "monoscan sim 3-D sweep, robot frame, metres");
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

}  // namespace monoscan::cli
