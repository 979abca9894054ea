#include "eval_jobs.hpp"

#include <cstddef>

#include <tbb/parallel_for.h>

#include "core/camera_model.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/frame_data.hpp"
#include "io/scan_sequence.hpp"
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

}  // namespace monoscan::cli
