#include "eval_jobs.hpp"

#include <cstddef>
#include <memory>
#include <mutex>
#include <utility>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "core/camera_model.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/frame_data.hpp"
#include "io/frame_labels.hpp"
#include "io/progress.hpp"
#include "io/scan_sequence.hpp"
#include "jobs.hpp"
#include "pipeline/patch_evaluation.hpp"
#include "scan/boundary_to_scan.hpp"

namespace monoscan::cli {

namespace {

// The beams of a scan index the truth by image column, so a scan of images of another width
// would be scored against the wrong columns without any error. `monoscan scan` lays its beams
// out with scan::beam_columns, whose first and last beams sit on the rightmost and the leftmost
// of evenly spaced columns whatever the lens: the scan's must sit there on the dataset's images.
void check_beams_fit_the_images(const std::vector<int>& columns, const CameraModel& camera,
                                const std::string& file, int line, const std::string& where) {
    if (columns.empty()) throw Error(file, line, where + "the scan has no beams");
    const std::vector<int> expected =
        scan::beam_columns(camera, static_cast<int>(columns.size()), 0).columns;
    if (columns.front() != expected.front() || columns.back() != expected.back()) {
        throw Error(file, line,
                    where + "its " + std::to_string(columns.size()) + " beams span image columns " +
                        std::to_string(columns.front()) + ".." + std::to_string(columns.back()) +
                        ", but on the dataset's " + std::to_string(camera.width) +
                        "-pixel-wide images they would span " + std::to_string(expected.front()) +
                        ".." + std::to_string(expected.back()) +
                        " (scanned from another dataset or image size?)");
    }
}

}  // namespace

void check_scans_fit_dataset(const std::vector<io::ScanRecord>& scans, const io::Dataset& dataset,
                             const std::filesystem::path& dataset_dir, int panorama_width,
                             const std::string& scans_file) {
    const CameraModel& cam = dataset.info.camera;
    for (const auto& s : scans) {
        const std::string where = "frame " + std::to_string(s.frame) + ": ";
        if (s.frame >= static_cast<int>(dataset.frames.size()))
            throw Error(scans_file, s.line, where + "not in the dataset");
        if (panorama_width > 0) {
            for (const int c : s.columns)
                if (c < 0 || c >= panorama_width)
                    throw Error(scans_file, s.line, where + "a column outside the panorama");
        } else {
            check_beams_fit_the_images(s.columns, cam, scans_file, s.line, where);
        }
        io::check_scan_is_of_frame(s, dataset.frames[static_cast<std::size_t>(s.frame)], scans_file,
                                   (dataset_dir / "frames.csv").string());
    }
}

void add_range_metrics(nlohmann::json& metrics, const scan::RangeErrorStats& range_stats) {
    const auto or_null = [](bool known, double v) { return known ? nlohmann::json(v) : nullptr; };
    metrics["range_m_rmse"] = or_null(range_stats.count > 0, range_stats.rmse());
    metrics["range_within_1sigma"] = or_null(range_stats.with_sigma > 0, range_stats.within1());
    metrics["range_within_2sigma"] = or_null(range_stats.with_sigma > 0, range_stats.within2());
    metrics["range_rmse_beams"] = range_stats.count;
    metrics["range_sigma_beams"] = range_stats.with_sigma;
}

void write_eval_overlays(const std::filesystem::path& dir, const io::Dataset& dataset,
                         const std::vector<io::ScanRecord>& scans,
                         const std::function<bool(std::size_t)>& wanted,
                         const std::function<cv::Mat(std::size_t, const cv::Mat&)>& overlay) {
    std::filesystem::create_directories(dir / "overlays");
    tbb::parallel_for(std::size_t{0}, scans.size(), [&](std::size_t k) {
        if (!wanted(k)) return;
        const io::ScanRecord& s = scans[k];
        const cv::Mat image =
            io::load_frame_image(dataset, dataset.frames[static_cast<std::size_t>(s.frame)]);
        io::write_image_atomic(dir / "overlays" / io::frame_file_name(s.frame, ".png"),
                               overlay(k, image));
    });
}

std::vector<FrameEval> evaluate_frames(const io::Dataset& dataset,
                                       const std::vector<io::ScanRecord>& scans, int panorama_width,
                                       const std::optional<pipeline::PixelLaserModel>& model,
                                       const std::filesystem::path& model_path, bool quiet) {
    const CameraModel& cam = dataset.info.camera;
    const int beams = scans.empty() ? 0 : static_cast<int>(scans.front().columns.size());
    tbb::enumerable_thread_specific<std::unique_ptr<pipeline::PixelLaserScanner>> scanners(
        [&] { return make_scanner(*model, model_path, dataset, beams); });
    if (model) scanners.local() = make_scanner(*model, model_path, dataset, beams);

    std::vector<FrameEval> frames(scans.size());
    io::Progress progress("eval", scans.size(), quiet);
    std::mutex progress_mutex;
    tbb::parallel_for(std::size_t{0}, scans.size(), [&](std::size_t k) {
        const io::ScanRecord& s = scans[k];
        const auto& rec = dataset.frames[static_cast<std::size_t>(s.frame)];
        FrameEval& f = frames[k];
        if (panorama_width > 0) {
            if (!rec.truth.empty()) {
                io::ColumnTruth t =
                    io::read_column_truth(dataset.resolve(rec.truth), panorama_width);
                f.truth.known = true;
                f.truth.columns.boundary_row = std::move(t.boundary_row);
                f.truth.columns.floor_range_m = std::move(t.floor_range_m);
            }
        } else {
            f.truth = io::load_frame_labels(dataset, rec);
        }
        f.scored = f.truth.known;
        if (f.scored && model) {
            auto& scanner = *scanners.local();
            scanner.scan(io::load_frame_image(dataset, rec), rec.stamp);
            auto scores =
                pipeline::score_frame_patches(scanner, f.truth, cam.width, cam.height, s.frame);
            f.patches = std::move(scores.outcomes);
            f.wrong = std::move(scores.wrong);
        }
        const std::lock_guard lock(progress_mutex);
        progress.tick();
    });
    progress.finish();
    return frames;
}

}  // namespace monoscan::cli
