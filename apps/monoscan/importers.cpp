#include "importers.hpp"

#include <glob.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <tuple>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "camera/floor_frame.hpp"
#include "camera/floor_from_depth.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/camera_yaml.hpp"
#include "io/dataset.hpp"
#include "io/images.hpp"
#include "io/progress.hpp"
#include "io/staged_dataset.hpp"
#include "io/text.hpp"
#include "io/tum_trajectory.hpp"
#include "pipeline/evaluation.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;

namespace {
std::string frame_name(int i, const char* ext) {
    std::ostringstream s;
    s << std::setw(6) << std::setfill('0') << i << ext;
    return s.str();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The per-field median of the frames' height, pitch and roll; the other fields from `base`.
CameraMounting median_mounting(const std::vector<CameraMounting>& mountings,
                               CameraMounting base = {}) {
    std::vector<double> h, p, r;
    for (const auto& m : mountings) {
        h.push_back(m.height_m);
        p.push_back(m.pitch_rad);
        r.push_back(m.roll_rad);
    }
    base.height_m = median(h);
    base.pitch_rad = median(p);
    base.roll_rad = median(r);
    return base;
}

// Pairs two globs' matches in sorted order; their counts must agree.
std::pair<std::vector<fs::path>, std::vector<fs::path>> paired(const std::string& a,
                                                               const std::string& b) {
    auto first = expand_glob(a);
    auto second = expand_glob(b);
    if (first.size() != second.size())
        throw Error(b, 0,
                    "matches " + std::to_string(second.size()) + " files but '" + a + "' matches " +
                        std::to_string(first.size()));
    return {std::move(first), std::move(second)};
}

// The time in a file name such as TUM's "1305031102.175304.png" (the whole stem a number).
std::optional<double> stamp_of(const fs::path& file) {
    const std::string stem = file.stem().string();
    double t = 0;
    const auto [end, ec] = std::from_chars(stem.data(), stem.data() + stem.size(), t);
    if (stem.empty() || ec != std::errc() || end != stem.data() + stem.size() || !std::isfinite(t))
        return std::nullopt;
    return t;
}

// When every file's name is a time: sorts the files by it (names of different widths, such as
// 9.5 and 10.0, do not sort by time) and returns the times in that order.
std::optional<std::vector<double>> times_of(std::vector<fs::path>& files) {
    std::vector<std::pair<double, fs::path>> timed;
    for (const auto& f : files) {
        const auto t = stamp_of(f);
        if (!t) return std::nullopt;
        timed.emplace_back(*t, f);
    }
    std::stable_sort(timed.begin(), timed.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<double> times;
    for (std::size_t k = 0; k < timed.size(); ++k) {
        times.push_back(timed[k].first);
        files[k] = timed[k].second;
    }
    return times;
}

struct RgbdPair {
    fs::path color, depth;
    std::optional<double> stamp;  ///< the colour image's time, when its name gives one
};

// Colour and depth images that belong together. When every name is a time (TUM RGB-D: the two
// cameras run unsynchronised, with different frame counts), each colour image takes the depth
// image nearest in time within max_dt, as TUM's associate.py does: candidate pairs in order of
// their time difference, each image used once; colour images without one are left out.
// Otherwise the two globs pair in sorted order and their counts must agree.
std::vector<RgbdPair> rgbd_pairs(const std::string& color_glob, const std::string& depth_glob,
                                 double max_dt) {
    auto colors = expand_glob(color_glob), depths = expand_glob(depth_glob);
    const auto color_times = times_of(colors), depth_times = times_of(depths);
    std::vector<RgbdPair> pairs;
    if (!color_times || !depth_times) {
        const auto [a, b] = paired(color_glob, depth_glob);
        for (std::size_t k = 0; k < a.size(); ++k) pairs.push_back({a[k], b[k], std::nullopt});
        return pairs;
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
    return pairs;
}

// A new dataset, written into `staged` (which the caller commits when every file is written),
// with the frame table filled in by the caller.
io::Dataset new_dataset(const io::StagedDataset& staged, const std::string& source,
                        const CameraModel& cam, double range_max_m) {
    io::Dataset d;
    d.root = staged.path();
    d.info.name = staged.target().filename().string();
    d.info.source = source;
    d.info.camera = cam;
    d.info.range_max_m = range_max_m;
    return d;
}

// Depth images and label images often have an invalid rim at the bottom of the frame. Going up
// each column, unknown pixels below the first known one take its label when it is floor, so a
// column that starts on floor has a known floor-to-obstacle transition (the truth convention).
void fill_unknown_bottom_rim(Mask& m) {
    for (int c = 0; c < m.width; ++c) {
        int r = m.height - 1;
        while (r >= 0 && m.at(r, c) == Mask::kUnknown) --r;
        if (r < 0 || m.at(r, c) != Mask::kTraversable) continue;
        for (int k = r + 1; k < m.height; ++k) m.at(k, c) = Mask::kTraversable;
    }
}

// Writes the frame's labels: the mask and the truth derived from it with `cam`.
// A new frame record numbered i, with its colour image written into the dataset.
io::FrameRecord write_frame_image(io::Dataset& d, const cv::Mat& bgr, int i) {
    io::FrameRecord rec;
    rec.index = i;
    rec.stamp = i;
    rec.image = "images/" + frame_name(i, ".png");
    io::write_image_atomic(d.resolve(rec.image), bgr);
    return rec;
}

void write_labels(io::Dataset& d, io::FrameRecord& rec, const Mask& mask, const CameraModel& cam,
                  int i) {
    rec.mask = "masks/" + frame_name(i, ".png");
    io::write_mask(d.resolve(rec.mask), mask);
    const pipeline::ColumnReference ref =
        pipeline::reference_from_mask(mask, cam, d.info.range_max_m);
    rec.truth = "truth/" + frame_name(i, ".csv");
    io::write_column_truth(d.resolve(rec.truth), {ref.boundary_row, ref.floor_range_m});
}

std::string share(const Mask& m, std::uint8_t value) {
    const auto n = std::count(m.data.begin(), m.data.end(), value);
    std::ostringstream s;
    s << std::fixed << std::setprecision(1)
      << 100.0 * static_cast<double>(n) / static_cast<double>(m.data.size()) << "%";
    return s.str();
}

std::string mounting_text(const CameraMounting& m) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "height " << m.height_m << " m, pitch "
      << std::setprecision(2) << m.pitch_rad * 180 / M_PI << " deg, roll "
      << m.roll_rad * 180 / M_PI << " deg";
    return s.str();
}
}  // namespace

std::vector<fs::path> expand_glob(const std::string& pattern) {
    glob_t g{};
    const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
    std::vector<fs::path> out;
    if (rc == 0)
        for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
    globfree(&g);
    if (out.empty()) throw Error(pattern, 0, "no file matches");
    std::sort(out.begin(), out.end());
    return out;
}

// Above this the fitted floor is more likely a wrong depth scale than a real mounting.
constexpr double kPlausibleHeightM = 3.0;
// TUM's motion capture runs at 100 Hz; poses farther apart than this mean lost tracking.
constexpr double kMaxTrackingGapS = 0.1;

namespace {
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
               "a gap of more than 0.1 s between its poses)";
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
    const std::vector<RgbdPair> pairs = rgbd_pairs(o.color, o.depth, o.max_time_difference_s);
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
        rec.depth = "depth/" + frame_name(i, ".png");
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
             << mounting_text(fit.mounting) << "; mask floor " << share(mask, Mask::kTraversable)
             << ", obstacle " << share(mask, Mask::kObstacle) << ", unknown "
             << share(mask, Mask::kUnknown);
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
    const std::size_t unmatched = expand_glob(o.color).size() - pairs.size();
    if (unmatched > 0)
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

namespace {
// KITTI calib file: "key: v1 v2 ..." lines.
std::vector<double> calib_row(const fs::path& path, const std::string& key, std::size_t count) {
    io::LineReader reader(path);
    std::string line;
    while (reader.next(line)) {
        const auto colon = line.find(':');
        if (colon == std::string::npos || io::trim(line.substr(0, colon)) != key) continue;
        const auto fields = io::split_whitespace(std::string_view(line).substr(colon + 1));
        if (fields.size() != count)
            throw Error(path.string(), reader.line_number(),
                        key + ": expected " + std::to_string(count) + " numbers, got " +
                            std::to_string(fields.size()));
        std::vector<double> v;
        for (const auto f : fields)
            v.push_back(io::parse_finite(f, path.string(), reader.line_number(), key));
        return v;
    }
    throw Error(path.string(), 0, "no '" + key + "' line");
}

// The camera of a KITTI calib file: P2's intrinsics (rectified, so no distortion) and the
// mounting from Tr_cam_to_road, for images of width x height.
CameraModel kitti_camera(const fs::path& calib, int width, int height) {
    CameraModel cam;
    cam.width = width;
    cam.height = height;
    const auto p2 = calib_row(calib, "P2", 12);  // K [R | t], rectified: K is the left 3x3
    cam.fx = p2[0];
    cam.cx = p2[2];
    cam.fy = p2[5];
    cam.cy = p2[6];
    // Tr_cam_to_road maps camera points into the road frame (x right, y down, z forward; road
    // at y = 0): the road plane in the camera frame is -R_row1 . p - t_y = 0, normal up.
    const auto tr = calib_row(calib, "Tr_cam_to_road", 12);
    Eigen::Vector3d normal(-tr[4], -tr[5], -tr[6]);
    const double norm = normal.norm();
    cam.mounting = camera::mounting_from_floor_plane(normal / norm, -tr[7] / norm);
    try {
        cam.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(calib.string(), 0, e.what());
    }
    return cam;
}

// KITTI road labels: magenta (255,0,255) road -> 255, red (255,0,0) -> 0, anything else 128.
Mask kitti_mask(const fs::path& path, int width, int height) {
    const cv::Mat bgr = io::read_color_image(path, width, height);
    Mask m(width, height, Mask::kUnknown);
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c) {
            const cv::Vec3b px = bgr.at<cv::Vec3b>(r, c);
            const bool red = px[2] > 127, blue = px[0] > 127, green = px[1] > 127;
            if (red && blue && !green) m.at(r, c) = Mask::kTraversable;
            if (red && !blue && !green) m.at(r, c) = Mask::kObstacle;
        }
    // The road labels end in a full-width "not road" band a few rows high at the bottom of the
    // image (rows 371/372-374 in both shared frames), under the road the car stands on. No real
    // road image has a bottom row without road, so rows below the lowest row with any road are
    // the labelling's rim: unknown, not obstacle (fill_unknown_bottom_rim then extends the road).
    int r = height - 1;
    auto has_road = [&](int row) {
        for (int c = 0; c < width; ++c)
            if (m.at(row, c) == Mask::kTraversable) return true;
        return false;
    };
    while (r >= 0 && !has_road(r)) --r;
    if (r >= 0)
        for (int k = r + 1; k < height; ++k)
            for (int c = 0; c < width; ++c) m.at(k, c) = Mask::kUnknown;
    return m;
}
}  // namespace

ImportReport import_kitti(const KittiImportOptions& o, bool quiet) {
    // Without labels (KITTI's testing frames) the frames are imported for scanning only.
    std::vector<fs::path> images, labels;
    if (o.labels.empty())
        images = expand_glob(o.images);
    else
        std::tie(images, labels) = paired(o.images, o.labels);
    // KITTI road ships one calibration per frame: its Tr_cam_to_road is that frame's road
    // plane, fitted to its own laser scan, so the mounting moves with the car's pitch and the
    // road's slope. One file for every frame is also accepted.
    std::vector<fs::path> calibs =
        fs::is_regular_file(o.calib) ? std::vector<fs::path>{o.calib} : expand_glob(o.calib);
    if (calibs.size() != 1 && calibs.size() != images.size())
        throw Error(o.calib, 0,
                    "matches " + std::to_string(calibs.size()) +
                        " files; give one calibration for every frame or one per image (" +
                        std::to_string(images.size()) + ")");
    const cv::Mat first = io::read_color_image(images.front());
    const CameraModel cam = kitti_camera(calibs.front(), first.cols, first.rows);
    io::StagedDataset staged(o.out);
    io::Dataset d = new_dataset(staged, "kitti-road", cam, o.range_max_m);
    // Every calibration is read before anything is written.
    std::vector<CameraModel> frame_cams;
    std::vector<CameraMounting> mountings;
    for (const fs::path& calib : calibs) {
        frame_cams.push_back(kitti_camera(calib, cam.width, cam.height));
        const CameraModel& c = frame_cams.back();
        // One dataset has one camera: the frames must share the intrinsics (one drive).
        if (c.fx != cam.fx || c.fy != cam.fy || c.cx != cam.cx || c.cy != cam.cy)
            throw Error(calib.string(), 0,
                        "P2 differs from that of " + calibs.front().string() +
                            "; import the frames of each drive into a dataset of their own");
        mountings.push_back(c.mounting);
    }
    ImportReport report;
    io::Progress progress("import", images.size(), quiet);
    for (std::size_t k = 0; k < images.size(); ++k) {
        const int i = static_cast<int>(k);
        const CameraModel& frame_cam = frame_cams[calibs.size() == 1 ? 0 : k];
        io::FrameRecord rec =
            write_frame_image(d, io::read_color_image(images[k], cam.width, cam.height), i);
        std::string note = images[k].filename().string(), sep = ": ";
        if (!labels.empty()) {
            Mask mask = kitti_mask(labels[k], cam.width, cam.height);
            fill_unknown_bottom_rim(mask);
            // Labels with this frame's own road plane: its true geometry.
            write_labels(d, rec, mask, frame_cam, i);
            note += sep + "road " + share(mask, Mask::kTraversable) + ", not road " +
                    share(mask, Mask::kObstacle) + ", unlabelled " + share(mask, Mask::kUnknown);
            sep = "; ";
        }
        if (calibs.size() > 1) note += sep + mounting_text(frame_cam.mounting);
        report.notes.push_back(note);
        d.frames.push_back(rec);
        progress.tick();
    }
    progress.finish();
    d.info.camera.mounting = median_mounting(mountings, cam.mounting);
    io::write_dataset(d);
    staged.commit();
    report.frames = static_cast<int>(d.frames.size());
    report.camera = d.info.camera;
    report.notes.push_back(std::string(calibs.size() > 1 ? "dataset mounting (median): "
                                                         : "mounting from Tr_cam_to_road: ") +
                           mounting_text(d.info.camera.mounting));
    return report;
}

ImportReport import_images(const ImagesImportOptions& o, bool quiet) {
    // Hand-made masks pair with the images in name order, as the other importers pair files.
    std::vector<fs::path> images, masks;
    if (o.masks.empty())
        images = expand_glob(o.images);
    else
        std::tie(images, masks) = paired(o.images, o.masks);
    std::vector<std::optional<double>> stamps;
    for (const auto& f : images) stamps.push_back(stamp_of(f));
    // Names that are all times (a TUM sequence's rgb/ folder) order the frames by time.
    std::vector<std::size_t> order(images.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const bool timed =
        std::all_of(stamps.begin(), stamps.end(), [](const auto& t) { return t.has_value(); });
    if (timed)
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return *stamps[a] < *stamps[b]; });
    const CameraModel cam = io::read_camera_yaml(o.camera);
    io::StagedDataset staged(o.out);
    io::Dataset d =
        new_dataset(staged, o.masks.empty() ? "images" : "images + masks", cam, o.range_max_m);
    ImportReport report;
    io::Progress progress("import", images.size(), quiet);
    for (const std::size_t k : order) {
        const int i = static_cast<int>(d.frames.size());
        io::FrameRecord rec =
            write_frame_image(d, io::read_color_image(images[k], cam.width, cam.height), i);
        if (timed) rec.stamp = *stamps[k];
        if (!masks.empty()) {
            const Mask mask = io::read_mask(masks[k], cam.width, cam.height);
            write_labels(d, rec, mask, cam, i);
            report.notes.push_back(
                images[k].filename().string() + " + " + masks[k].filename().string() + ": floor " +
                share(mask, Mask::kTraversable) + ", obstacle " + share(mask, Mask::kObstacle) +
                ", unknown " + share(mask, Mask::kUnknown));
        }
        d.frames.push_back(rec);
        progress.tick();
    }
    progress.finish();
    io::write_dataset(d);
    staged.commit();
    report.frames = static_cast<int>(d.frames.size());
    report.camera = cam;
    return report;
}

namespace {
// FFmpeg reads nearly every container and codec; OpenCV's own MJPEG reader is the fallback
// where FFmpeg is missing. The backends' log lines are silenced: a file that cannot be read
// gives the one-line error below, not a page of backend messages.
cv::VideoCapture open_video(const fs::path& file) {
    const auto level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    cv::VideoCapture video;
    for (const int api : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG}) {
        try {
            if (video.open(file.string(), api)) break;
        } catch (const cv::Exception&) {  // a backend that rejects the file by throwing
        }
    }
    cv::utils::logging::setLogLevel(level);
    if (!video.isOpened())
        throw Error(file.string(), 0, "cannot be read as a video (tried FFmpeg and MJPEG)");
    return video;
}
}  // namespace

ImportReport import_video(const VideoImportOptions& o, bool quiet) {
    if (o.every < 1) throw Error("--every must be >= 1");
    if (o.max_frames < 0) throw Error("--max-frames must be >= 0");
    if (!(o.start_s >= 0)) throw Error("--start must be >= 0");
    if (!fs::is_regular_file(o.video)) throw Error(o.video.string(), 0, "no such file");
    const CameraModel cam = io::read_camera_yaml(o.camera);
    cv::VideoCapture video = open_video(o.video);
    // The stamps come from the frame rate: a robot's camera records at a constant rate, and
    // the backends' per-frame times are not reliable for every container.
    const double fps = video.get(cv::CAP_PROP_FPS);
    const auto stamp_of_index = [fps](long long index) {
        return fps > 0 ? static_cast<double>(index) / fps : static_cast<double>(index);
    };
    const double count = video.get(cv::CAP_PROP_FRAME_COUNT);  // an estimate, may be 0
    std::size_t expected = count > 0 ? static_cast<std::size_t>(count) / o.every : 0;
    if (o.max_frames > 0) expected = std::min<std::size_t>(expected, o.max_frames);
    io::StagedDataset staged(o.out);
    io::Dataset d = new_dataset(staged, "video " + o.video.filename().string(), cam, o.range_max_m);
    io::Progress progress("import", expected, quiet);
    cv::Mat frame;
    long long index = 0, since_start = 0;  // frames read; of them, at or after --start
    for (; video.grab(); ++index) {
        const double stamp = stamp_of_index(index);
        if (stamp < o.start_s || since_start++ % o.every != 0) continue;
        if (!video.retrieve(frame) || frame.empty())
            throw Error(o.video.string(), 0,
                        "frame " + std::to_string(index) + " cannot be decoded");
        if (frame.cols != cam.width || frame.rows != cam.height)
            throw Error(o.video.string(), 0,
                        "frames are " + std::to_string(frame.cols) + "x" +
                            std::to_string(frame.rows) + " but " + o.camera.string() + " is for " +
                            std::to_string(cam.width) + "x" + std::to_string(cam.height));
        if (frame.type() != CV_8UC3) {
            cv::Mat bgr;
            if (frame.channels() == 1)
                cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
            else
                frame.convertTo(bgr, CV_8UC3);
            frame = bgr;
        }
        io::FrameRecord rec = write_frame_image(d, frame, static_cast<int>(d.frames.size()));
        rec.stamp = stamp;
        d.frames.push_back(rec);
        progress.tick();
        if (o.max_frames > 0 && static_cast<int>(d.frames.size()) >= o.max_frames) break;
    }
    progress.finish();
    if (d.frames.empty())
        throw Error(o.video.string(), 0,
                    index == 0 ? "no frame can be read"
                               : "no frame at or after " + io::format_number(o.start_s) +
                                     " s (the video has " + std::to_string(index) + " frames)");
    io::write_dataset(d);
    staged.commit();
    ImportReport report;
    report.frames = static_cast<int>(d.frames.size());
    report.camera = cam;
    std::ostringstream note;
    note << o.video.filename().string() << ": " << index << " frames read at "
         << io::format_number(fps) << " frames/s, kept " << d.frames.size() << " (one in "
         << o.every << ")";
    report.notes.push_back(note.str());
    return report;
}

}  // namespace monoscan::cli
