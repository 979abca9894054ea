// `monoscan import kitti`: KITTI road frames, their road labels and calibrations.
#include "importers.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "camera/floor_from_depth.hpp"
#include "core/error.hpp"
#include "import_common.hpp"
#include "io/camera_yaml.hpp"
#include "io/images.hpp"
#include "io/kitti_calib.hpp"
#include "io/progress.hpp"
#include "io/text.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;
using namespace import_detail;

namespace {
// KITTI calib file: "key: v1 v2 ..." lines (io/kitti_calib.hpp).
std::vector<double> calib_row(const fs::path& path, const std::string& key, std::size_t count) {
    return io::read_kitti_calib_row(path, key, count);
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
    const auto [images, labels] = paired_if_given(o.images, o.labels);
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
    // Every calibration is read before anything is written.
    std::vector<CameraModel> frame_cams;
    std::vector<CameraMounting> mountings;
    for (const fs::path& calib : calibs) {
        frame_cams.push_back(kitti_camera(calib, first.cols, first.rows));
        const CameraModel &c = frame_cams.back(), &f = frame_cams.front();
        // One dataset has one camera: the frames must share the intrinsics (one drive).
        if (c.fx != f.fx || c.fy != f.fy || c.cx != f.cx || c.cy != f.cy)
            throw Error(calib.string(), 0,
                        "P2 differs from that of " + calibs.front().string() +
                            "; import the frames of each drive into a dataset of their own");
        mountings.push_back(c.mounting);
    }
    const CameraModel& cam = frame_cams.front();
    io::StagedDataset staged(o.out);
    io::Dataset d = new_dataset(staged, "kitti-road", cam, o.range_max_m);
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
            note += sep + mask_shares(mask, "road", "not road", "unlabelled");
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

}  // namespace monoscan::cli
