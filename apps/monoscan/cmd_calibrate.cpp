// `monoscan calibrate`: camera intrinsics from chessboard images (OpenCV chessboard detection
// with sub-pixel refinement, 5-term distortion), written as OpenCV's camera YAML.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <opencv2/imgproc.hpp>

#include "camera/calibration.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "importers.hpp"
#include "io/camera_yaml.hpp"
#include "io/images.hpp"
#include "io/progress.hpp"

namespace monoscan::cli {
namespace {

struct CalibrateOptions {
    std::string images;
    std::string board;
    double square_m = 0.0;
    std::filesystem::path out;
    bool fix_aspect_ratio = false;
    double outlier_factor = 0.0;
    int min_views = 3;
};

void run(const CalibrateOptions& o, const GlobalOptions& global) {
    camera::ChessboardSpec board;
    camera::CalibrationConfig cfg;
    cfg.fix_aspect_ratio = o.fix_aspect_ratio;
    cfg.outlier_factor = o.outlier_factor;
    cfg.min_views = o.min_views;
    try {
        board = camera::ChessboardSpec::parse(o.board, o.square_m);
        cfg.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const auto files = expand_glob(o.images);

    // Detect boards one image at a time (keeps memory flat, shows progress).
    std::vector<std::vector<cv::Point2f>> corners(files.size());
    std::vector<bool> size_mismatch(files.size(), false);
    cv::Size size;
    {
        io::Progress progress("finding boards", files.size(), global.quiet);
        for (std::size_t i = 0; i < files.size(); ++i, progress.tick()) {
            const cv::Mat colour = io::read_color_image(files[i]);
            if (i == 0) size = colour.size();
            if (colour.size() != size) {
                size_mismatch[i] = true;
                continue;
            }
            cv::Mat grey;
            cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
            if (auto found = camera::find_chessboard(grey, board, cfg.subpix_half_window_px))
                corners[i] = std::move(*found);
        }
    }
    camera::CalibrationResult result = camera::calibrate_from_corners(corners, size, board, cfg);
    for (std::size_t i = 0; i < files.size(); ++i)
        if (size_mismatch[i]) result.views[i].status = camera::ViewStatus::kSizeMismatch;

    std::printf("%-40s %-30s %s\n", "view", "status", "rms_px");
    for (std::size_t i = 0; i < files.size(); ++i) {
        const auto& v = result.views[i];
        const bool has_error =
            v.status == camera::ViewStatus::kUsed || v.status == camera::ViewStatus::kOutlier;
        std::printf("%-40s %-30s %s\n", files[i].filename().string().c_str(),
                    camera::to_string(v.status),
                    has_error ? std::to_string(v.rms_px).substr(0, 5).c_str() : "-");
    }
    if (!result.ok) throw Error(o.images, 0, result.reason);

    // Keep a mounting already stored in the output file (calibrate only changes intrinsics).
    CameraModel cam = result.camera;
    if (std::filesystem::exists(o.out)) {
        try {
            cam.mounting = io::read_camera_yaml(o.out).mounting;
        } catch (const Error&) {
            // Not a camera file we can read: it is replaced whole.
        }
    }
    io::CalibrationRecord record;
    record.avg_reprojection_error_px = result.rms_px;
    record.nr_of_frames = result.used_views();
    io::write_camera_yaml(o.out, cam, record);
    std::printf(
        "used %d of %zu views\nfx %.3f  fy %.3f  cx %.3f  cy %.3f\n"
        "distortion k1 %.5f k2 %.5f p1 %.5f p2 %.5f k3 %.5f\n"
        "reprojection error: rms %.3f px over all corners\nwrote %s\n",
        result.used_views(), files.size(), cam.fx, cam.fy, cam.cx, cam.cy, cam.distortion[0],
        cam.distortion[1], cam.distortion[2], cam.distortion[3], cam.distortion[4], result.rms_px,
        o.out.string().c_str());
}

}  // namespace

void register_calibrate(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "calibrate", "calibrate camera intrinsics (5-term distortion) from chessboard images");
    auto o = std::make_shared<CalibrateOptions>();
    cmd->add_option("--images", o->images, "glob of chessboard images, e.g. 'calib/*.jpg'")
        ->required();
    cmd->add_option("--board", o->board, "inner corners <cols>x<rows>, e.g. 9x6")->required();
    cmd->add_option("--square", o->square_m, "square side, metres")
        ->required()
        ->check(greater_than(0.0));
    cmd->add_option("--out", o->out, "camera YAML to write (OpenCV layout)")->required();
    cmd->add_flag("--fix-aspect-ratio", o->fix_aspect_ratio, "force fx = fy");
    cmd->add_option("--reject-outliers", o->outlier_factor,
                    "reject views whose rms error exceeds this many times the median view's "
                    "and recalibrate (0 = keep all)")
        ->capture_default_str();
    cmd->add_option("--min-views", o->min_views, "fewest boards needed")->capture_default_str();
    cmd->callback([o, &global] { run(*o, global); });
}

}  // namespace monoscan::cli
