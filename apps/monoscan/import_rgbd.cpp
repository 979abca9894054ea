// `monoscan import rgbd`: colour + depth pairs (TUM RGB-D and others); the floor plane in each
// depth image labels the frame and gives its mounting; a TUM trajectory gives the robot poses.
#include "importers.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <tuple>

#include <opencv2/core.hpp>

#include "camera/floor_frame.hpp"
#include "camera/floor_from_depth.hpp"
#include "core/error.hpp"
#include "import_common.hpp"
#include "io/camera_yaml.hpp"
#include "io/images.hpp"
#include "io/progress.hpp"
#include "io/text.hpp"
#include "io/tum_trajectory.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;
using namespace import_detail;

namespace {
// When every file's name is a time: sorts the files by it and returns the times in that order.
std::optional<std::vector<double>> times_of(std::vector<fs::path>& files) {
    const auto named = named_times(files);
    if (!named) return std::nullopt;
    std::vector<fs::path> sorted;
    std::vector<double> times;
    for (const std::size_t k : named->order) {
        sorted.push_back(files[k]);
        times.push_back(named->times[k]);
    }
    files = std::move(sorted);
    return times;
}

struct RgbdPair {
    fs::path color, depth;
    std::optional<double> stamp;  ///< the colour image's time, when its name gives one
};
struct RgbdPairs {
    std::vector<RgbdPair> pairs;
    std::size_t unmatched_colors = 0;  ///< colour images without a depth image near in time
};

// Colour and depth images that belong together. When every name is a time (TUM RGB-D: the two
// cameras run unsynchronised, with different frame counts), each colour image takes the depth
// image nearest in time within max_dt, as TUM's associate.py does: candidate pairs in order of
// their time difference, each image used once; colour images without one are left out.
// Otherwise the two globs pair in sorted order and their counts must agree.
RgbdPairs rgbd_pairs(const std::string& color_glob, const std::string& depth_glob, double max_dt) {
    auto colors = expand_glob(color_glob), depths = expand_glob(depth_glob);
    const auto color_times = times_of(colors), depth_times = times_of(depths);
    RgbdPairs result;
    std::vector<RgbdPair>& pairs = result.pairs;
    if (!color_times || !depth_times) {
        const auto [a, b] = paired(color_glob, depth_glob);
        for (std::size_t k = 0; k < a.size(); ++k) pairs.push_back({a[k], b[k], std::nullopt});
        return result;
    }
    const std::vector<double>& tc = *color_times;  // in time order, as colors now are
    const std::vector<double>& td = *depth_times;
    struct Candidate {
        double dt;
        std::size_t color, depth;
    };
    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < colors.size(); ++i)
        for (auto j = static_cast<std::size_t>(
                 std::lower_bound(td.begin(), td.end(), tc[i] - max_dt) - td.begin());
             j < td.size() && td[j] <= tc[i] + max_dt; ++j) {
            const double dt = std::abs(tc[i] - td[j]);
            if (dt < max_dt) candidates.push_back({dt, i, j});
        }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
        return std::tie(x.dt, x.color, x.depth) < std::tie(y.dt, y.color, y.depth);
    });
    std::vector<char> color_used(colors.size(), 0), depth_used(depths.size(), 0);
    std::vector<std::size_t> depth_of(colors.size(), depths.size());
    for (const Candidate& c : candidates)
        if (!color_used[c.color] && !depth_used[c.depth]) {
            color_used[c.color] = depth_used[c.depth] = 1;
            depth_of[c.color] = c.depth;
        }
    for (std::size_t i = 0; i < colors.size(); ++i)  // in time order
        if (depth_of[i] < depths.size()) pairs.push_back({colors[i], depths[depth_of[i]], tc[i]});
    if (pairs.empty())
        throw Error(depth_glob, 0,
                    "no depth image within " + io::format_number(max_dt) +
                        " s of any colour image (times from the file names)");
    result.unmatched_colors = colors.size() - pairs.size();
    return result;
}

// Above this the fitted floor is more likely a wrong depth scale than a real mounting.
constexpr double kPlausibleHeightM = 3.0;
// TUM's motion capture runs at 100 Hz; poses farther apart than this mean lost tracking.
constexpr double kMaxTrackingGapS = 0.1;

// gt_pose of each frame with a camera pose: the robot below the camera on the floor whose up
// direction the frames' floor normals give in the trajectory's world. Returns the report line.
std::string set_ground_truth_poses(io::Dataset& d,
                                   const std::vector<std::optional<Eigen::Isometry3d>>& poses,
                                   const std::vector<Eigen::Vector3d>& normals) {
    std::vector<Eigen::Isometry3d> with_pose;
    std::vector<Eigen::Vector3d> their_normals;
    for (std::size_t k = 0; k < poses.size(); ++k)
        if (poses[k]) {
            with_pose.push_back(*poses[k]);
            their_normals.push_back(normals[k]);
        }
    if (with_pose.empty())
        return "ground truth: no frame has a pose (each lies outside the trajectory's times or in "
               "a gap of more than " +
               io::format_number(kMaxTrackingGapS) + " s between its poses)";
    const camera::FloorFrame floor(camera::world_up(with_pose, their_normals));
    for (std::size_t k = 0; k < poses.size(); ++k)
        if (poses[k]) d.frames[k].gt_pose = floor.robot_pose(*poses[k]);
    std::ostringstream note;
    note << "ground truth: robot poses for " << with_pose.size() << " of " << poses.size()
         << " frames; the trajectory's up is (" << std::fixed << std::setprecision(3)
         << floor.up.x() << ", " << floor.up.y() << ", " << floor.up.z() << ")";
    return note.str();
}
}  // namespace

ImportReport import_rgbd(const RgbdImportOptions& o, bool quiet) {
    if (!(o.depth_scale_m > 0)) throw Error("--depth-scale must be > 0");
    if (!(o.max_time_difference_s > 0)) throw Error("--max-time-difference must be > 0");
    const RgbdPairs paired_files = rgbd_pairs(o.color, o.depth, o.max_time_difference_s);
    const std::vector<RgbdPair>& pairs = paired_files.pairs;
    std::vector<camera::StampedPose3> trajectory;
    if (!o.groundtruth.empty()) {
        trajectory = io::read_tum_trajectory(o.groundtruth);
        if (!pairs.front().stamp)
            throw Error(o.groundtruth.string(), 0,
                        "a trajectory needs the frames' times: colour images named by them "
                        "(TUM: 1305031102.175304.png)");
    }
    CameraModel cam = io::read_camera_yaml(o.camera);
    io::StagedDataset staged(o.out);  // the files go into place only when all are written
    io::Dataset d = new_dataset(staged, "rgbd", cam, o.range_max_m);
    d.info.depth_scale_m = o.depth_scale_m;
    ImportReport report;
    std::vector<CameraMounting> mountings;
    std::vector<std::string> without_floor;                      // "file: why"
    std::vector<std::optional<Eigen::Isometry3d>> camera_poses;  // per frame, with a trajectory
    std::vector<Eigen::Vector3d> floor_normals;
    io::Progress progress("import", pairs.size(), quiet);
    for (const RgbdPair& pair : pairs) {
        const int i = static_cast<int>(d.frames.size());
        const cv::Mat bgr = io::read_color_image(pair.color, cam.width, cam.height);
        const cv::Mat depth = io::read_depth(pair.depth, cam.width, cam.height);
        const camera::FloorPlaneFit fit = camera::fit_floor_plane(depth, o.depth_scale_m, cam);
        progress.tick();
        // A frame that sees no floor (a wall close up, a view of the ceiling) has no labels to
        // give; a sequence keeps its other frames, and the report says which were left out.
        if (!fit.ok()) {
            without_floor.push_back(pair.depth.filename().string() + ": " + fit.reason);
            continue;
        }
        mountings.push_back(fit.mounting);
        if (!trajectory.empty()) {
            camera_poses.push_back(camera::pose_at(trajectory, *pair.stamp, kMaxTrackingGapS));
            floor_normals.push_back(fit.normal_camera);
        }
        io::FrameRecord rec = write_frame_image(d, bgr, i);
        if (pair.stamp) rec.stamp = *pair.stamp;
        rec.depth = "depth/" + io::frame_file_name(i, ".png");
        io::write_depth(d.resolve(rec.depth), depth);
        // Labels with this frame's own floor: its true geometry.
        CameraModel frame_cam = cam;
        frame_cam.mounting = fit.mounting;
        Mask mask =
            camera::floor_mask_from_depth(depth, o.depth_scale_m, frame_cam, o.floor_tolerance_m);
        fill_unknown_bottom_rim(mask);
        write_labels(d, rec, mask, frame_cam, i);
        std::ostringstream note;
        note << pair.color.filename().string() << ": floor " << fit.inliers << " inliers, rms "
             << std::fixed << std::setprecision(3) << fit.rms_m << " m; "
             << mounting_text(fit.mounting) << "; mask " << mask_shares(mask);
        report.notes.push_back(note.str());
        d.frames.push_back(rec);
    }
    progress.finish();
    if (d.frames.empty()) {
        // Most often the depth scale is wrong (TUM's 1/5000 m against a Kinect driver's mm):
        // say what distances the readings become with it.
        const cv::Mat depth = io::read_depth(pairs.front().depth, cam.width, cam.height);
        std::vector<double> metres;
        for (int r = 0; r < depth.rows; ++r)
            for (int c = 0; c < depth.cols; ++c)
                if (const auto v = depth.at<std::uint16_t>(r, c); v > 0)
                    metres.push_back(v * o.depth_scale_m);
        std::ostringstream why;
        why << "no floor plane in any depth image (" << without_floor.front() << ")";
        if (!metres.empty())
            why << "; its median reading is " << std::setprecision(3) << median(metres)
                << " m at --depth-scale " << o.depth_scale_m
                << ": is the scale right? (TUM RGB-D: 0.0002, millimetres: 0.001)";
        throw Error(pairs.front().depth.string(), 0, why.str());
    }
    if (!trajectory.empty())
        report.notes.push_back(set_ground_truth_poses(d, camera_poses, floor_normals));
    // One camera for the dataset: the median mounting over the frames.
    d.info.camera.mounting = median_mounting(mountings, d.info.camera.mounting);
    io::write_dataset(d);
    staged.commit();
    report.frames = static_cast<int>(d.frames.size());
    report.camera = d.info.camera;
    if (!without_floor.empty())
        report.notes.push_back("left out, no floor plane: " + std::to_string(without_floor.size()) +
                               " frames (first " + without_floor.front() + ")");
    if (const std::size_t unmatched = paired_files.unmatched_colors; unmatched > 0)
        report.notes.push_back("left out, no depth image within " +
                               io::format_number(o.max_time_difference_s) +
                               " s: " + std::to_string(unmatched) + " colour images");
    report.notes.push_back("dataset mounting (median): " + mounting_text(d.info.camera.mounting));
    // A wrong depth scale still finds a plane, at the wrong distance: a camera on a robot or in
    // a hand is not this high.
    if (d.info.camera.mounting.height_m > kPlausibleHeightM) {
        std::ostringstream w;
        w << "the camera is " << std::fixed << std::setprecision(2)
          << d.info.camera.mounting.height_m << " m above the floor: is --depth-scale "
          << io::format_number(o.depth_scale_m)
          << " right? (TUM RGB-D: 0.0002, millimetres: 0.001)";
        report.warnings.push_back(w.str());
    }
    return report;
}

}  // namespace monoscan::cli
