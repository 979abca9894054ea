#include "report_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"
#include "io/eval_pictures.hpp"
#include "io/frame_data.hpp"
#include "io/frame_labels.hpp"
#include "io/html_report.hpp"
#include "io/images.hpp"
#include "io/map_server.hpp"
#include "io/pixellaser_model.hpp"
#include "io/progress.hpp"
#include "io/scan_sequence.hpp"
#include "io/scans_jsonl.hpp"
#include "io/svg_plot.hpp"
#include "io/text.hpp"
#include "io/trajectory_csv.hpp"
#include "jobs.hpp"
#include "pipeline/frame_truth.hpp"
#include "pipeline/patch_evaluation.hpp"

namespace monoscan::cli {
// Helpers in a named namespace: the unity build puts this file beside the other commands',
// whose anonymous-namespace helpers (fixed, ...) would clash.
namespace report_detail {

namespace fs = std::filesystem;
using pipeline::EvaluationResult;

std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) return "n/a";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

// Scans of another dataset would be scored against the wrong frames without any error: the
// scan count, each frame index and stamp must fit this frame table.
void check_scans_fit(const std::vector<io::ScanRecord>& scans, const io::Dataset& dataset,
                     const fs::path& scans_file) {
    const std::string file = scans_file.string();
    const std::string frames_file = (dataset.root / "frames.csv").string();
    if (scans.size() > dataset.frames.size())
        throw Error(file, 0,
                    std::to_string(scans.size()) + " scans for a dataset of " +
                        std::to_string(dataset.frames.size()) + " frames (" + frames_file +
                        "): scans of another dataset?");
    std::set<int> seen;
    for (const auto& s : scans) {
        const std::string where = "frame " + std::to_string(s.frame) + ": ";
        if (s.frame < 0 || s.frame >= static_cast<int>(dataset.frames.size()))
            throw Error(file, s.line, where + "not in the dataset (" + frames_file + ")");
        if (!seen.insert(s.frame).second) throw Error(file, s.line, where + "scanned twice");
        io::check_scan_is_of_frame(s, dataset.frames[static_cast<std::size_t>(s.frame)], file,
                                   frames_file);
        for (const int c : s.columns)
            if (c < 0 || c >= dataset.info.camera.width)
                throw Error(file, s.line,
                            where + "beam column " + std::to_string(c) +
                                " outside the dataset's images (width " +
                                std::to_string(dataset.info.camera.width) + ")");
    }
}

std::vector<io::ReportMetric> metrics(const EvaluationResult& r) {
    const auto count = [](std::size_t n) { return static_cast<double>(n); };
    // PixelLaser 3.2-3.3 and Fig. 5: 4.24 px and 91.2 cm mean, 4.1 cm median (test set B); the
    // median boundary error is "far lower" than the mean, without a number.
    std::vector<io::ReportMetric> rows{
        {"frames", "frames scored", static_cast<double>(r.frames), 1, 0, "", "28 images"},
        {"columns", "rays scored for the boundary", count(r.boundary_px.count), 1, 0, "", "2107"},
        {"boundary_px_mean", "boundary error, mean", r.boundary_px.mean, 1, 2, "px", "4.24 px"},
        {"boundary_px_median", "boundary error, median", r.boundary_px.median, 1, 2, "px",
         "\"far lower\""},
        {"boundary_px_with_missed_mean", "boundary error with missed rays, mean",
         r.boundary_px_with_missed.mean, 1, 2, "px", ""},
        {"range_m_mean", "range error, mean", r.range_m.mean, 100, 1, "cm", "91.2 cm"},
        {"range_m_median", "range error, median", r.range_m.median, 100, 1, "cm", "4.1 cm"},
        {"range_beams", "beams scored for range", count(r.range_m.count), 1, 0, "", ""},
        {"boundary_missed", "rays with no boundary found", count(r.boundary_missed), 1, 0, "", ""},
        {"boundary_spurious", "boundaries found where none is", count(r.boundary_spurious), 1, 0,
         "", ""},
        {"range_invalid", "beams with an invalid range", count(r.range_invalid), 1, 0, "", ""},
    };
    // PixelLaser 3.1, Fig. 3: "over 90% recognition" of its patches on every test set.
    if (r.patches > 0) {
        rows.push_back({"patch_accuracy", "patch classification accuracy", r.patch_accuracy, 100, 1,
                        "%", "> 90 %"});
        rows.push_back({"patches", "patches scored", count(r.patches), 1, 0, "", ""});
    }
    return rows;
}

std::vector<io::ReportFigure> histograms(const EvaluationResult& r) {
    io::ErrorHistogramStyles styles = io::error_histogram_styles(r);  // as eval draws them
    styles.boundary_px.title = "Boundary error per ray";  // the figure's caption names Fig. 5
    styles.range_m.title = "Range error per beam";
    return {{"PixelLaser Fig. 5, left", io::svg_histogram(r.boundary_errors_px, styles.boundary_px),
             "Positive: the search stopped below the true boundary (on the floor)."},
            {"PixelLaser Fig. 5, right", io::svg_histogram(r.range_errors_m, styles.range_m),
             "Positive: the scan sees the obstacle farther than it is."}};
}

const char* group_label(pipeline::RayGroup g) {
    switch (g) {
        case pipeline::RayGroup::kWithin:
            return "within 3 px";
        case pipeline::RayGroup::kNear:
            return "3-20 px off";
        case pipeline::RayGroup::kShortStop:
            return "stopped > 20 px short";
        case pipeline::RayGroup::kRunPast:
            return "ran > 20 px past";
        case pipeline::RayGroup::kThin:
            return "thin legs";
        case pipeline::RayGroup::kMissed:
            return "no boundary found";
    }
    return "?";
}

void add_error_groups(const EvaluationResult& r, io::ReportContent& c) {
    double px_total = 0.0, m_total = 0.0;
    for (const auto& g : r.groups) px_total += g.boundary_px_sum, m_total += g.range_m_sum;
    const auto share = [](double part, double total) {
        return total > 0.0 ? part / total : std::nan("");
    };
    c.error_groups.header = {"ray group", "rays", "share of boundary error",
                             "share of range error"};
    std::vector<std::pair<std::string, double>> bars;
    for (std::size_t k = 0; k < pipeline::kRayGroups; ++k) {
        const auto group = static_cast<pipeline::RayGroup>(k);
        const auto& g = r.groups[k];
        // Missed rays have no boundary error in pixels (evaluation.hpp).
        const double px = group == pipeline::RayGroup::kMissed ? std::nan("")
                                                               : share(g.boundary_px_sum, px_total);
        const double m = share(g.range_m_sum, m_total);
        const auto pct = [](double v) { return std::isfinite(v) ? fixed(100 * v, 1) + " %" : "-"; };
        c.error_groups.rows.push_back(
            {group_label(group), std::to_string(g.rays), pct(px), pct(m)});
        bars.emplace_back(group_label(group), m);
    }
    c.error_shares =
        io::ReportFigure{"Share of the summed range error by ray group", io::svg_share_bars(bars),
                         "A few rays that stop short or run past carry most of the "
                         "mean range error (the paper's outliers)."};
}

// The map as a PNG in the report folder (white free, black occupied, grey unknown, north up).
std::optional<io::SvgMapImage> write_map_image(const fs::path& yaml, const fs::path& out) {
    const io::MapServerMap map = io::read_map(yaml);
    if (std::abs(map.origin_yaw) > 1e-9)
        throw Error(yaml.string(), 0, "a rotated map (origin yaw != 0) cannot be drawn");
    cv::Mat img(map.height, map.width, CV_8UC1);
    for (int r = 0; r < map.height; ++r)
        for (int col = 0; col < map.width; ++col) {
            const int v = map.at(r, col);
            img.at<std::uint8_t>(map.height - 1 - r, col) =
                static_cast<std::uint8_t>(v < 0 ? 205 : 254 - (254 * std::min(v, 100)) / 100);
        }
    io::write_image_atomic(out / "map.png", img);
    return io::SvgMapImage{"map.png", map.origin_x, map.origin_y, map.width * map.resolution,
                           map.height * map.resolution};
}

std::optional<io::ReportFigure> trajectory(const ReportOptions& o, const io::Dataset& d) {
    std::vector<io::SvgTrack> tracks;
    io::SvgTrack truth{"true poses (frames.csv)", "#1a9850", {}};
    for (const auto& f : d.frames)
        if (f.gt_pose) truth.poses.push_back(*f.gt_pose);
    if (!truth.poses.empty()) tracks.push_back(truth);
    if (!o.slam.empty()) {
        io::SvgTrack est{"estimated (" + o.slam.filename().string() + ")", "#2166ac", {}};
        for (const auto& row : io::read_trajectory_csv(o.slam)) est.poses.push_back(row.pose);
        if (est.poses.empty()) throw Error(o.slam.string(), 0, "no pose in the trajectory");
        tracks.push_back(est);
    }
    if (tracks.empty()) return std::nullopt;
    const auto map = o.map.empty() ? std::nullopt : write_map_image(o.map, o.out);
    return io::ReportFigure{"Trajectories" + std::string(map ? " over the map" : ""),
                            io::svg_trajectories(tracks, map),
                            "Cropped to the trajectories plus 1 m."};
}

ReportSummary write_report_impl(const ReportOptions& o, bool quiet) {
    if (o.max_frames < 1) throw std::invalid_argument("max_frames: must be >= 1");
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const fs::path scans_path = o.scans / "scans.jsonl";
    if (!fs::exists(scans_path))
        throw Error(scans_path.string(), 0, "no such file (run 'monoscan scan' first)");
    const auto scans = io::read_scans_jsonl(scans_path);
    check_scans_fit(scans, dataset, scans_path);
    if (!o.slam.empty()) io::require_file(o.slam);
    if (!o.map.empty()) io::require_file(o.map);

    const CameraModel& cam = dataset.info.camera;
    // With the model the scans were made with, the patch sample too (as `eval --model`).
    std::unique_ptr<pipeline::PixelLaserScanner> scanner;
    if (!o.model.empty())
        scanner = make_scanner(io::load_pixellaser_model(o.model), o.model, dataset,
                               scans.empty() ? 0 : static_cast<int>(scans.front().columns.size()));

    pipeline::EvaluationConfig config;  // as `monoscan eval` configures it
    config.range_max_m = dataset.info.range_max_m;
    config.missed_row_px = pipeline::search_region_top(cam);
    pipeline::ScanEvaluator evaluator(config);

    // The frames in the viewer: at most max_frames, evenly spread from the first to the last.
    std::set<std::size_t> shown;
    const std::size_t n = scans.size(), k = static_cast<std::size_t>(o.max_frames);
    for (std::size_t i = 0; i < std::min(n, k); ++i)
        shown.insert(n <= k ? i : k == 1 ? 0 : (i * (n - 1) + (k - 1) / 2) / (k - 1));

    io::ReportContent c;
    std::vector<int> all_columns(static_cast<std::size_t>(cam.width));
    for (int col = 0; col < cam.width; ++col) all_columns[static_cast<std::size_t>(col)] = col;
    io::Progress progress("report", n, quiet);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& s = scans[i];
        const auto& rec = dataset.frames[static_cast<std::size_t>(s.frame)];
        const pipeline::FrameTruth labels = io::load_frame_labels(dataset, rec);
        const pipeline::ColumnReference* truth = labels.known ? &labels.columns : nullptr;
        std::string caption = std::to_string(s.columns.size()) + " beams, no ground truth";
        cv::Mat bgr;
        if (truth) {
            const pipeline::FrameScanEval fe{
                s.columns,           s.boundary,           s.raw_boundary, s.scan.ranges,
                truth->boundary_row, truth->floor_range_m, truth->thin};
            try {
                evaluator.add_frame(fe);
            } catch (const std::invalid_argument& e) {
                throw Error(scans_path.string(), s.line,
                            "frame " + std::to_string(s.frame) + ": " + e.what());
            }
            if (scanner) {  // as eval --model: the frame scanned again, its patch sample scored
                bgr = io::load_frame_image(dataset, rec);
                scanner->scan(bgr, rec.stamp);
                evaluator.add_patches(
                    pipeline::score_frame_patches(*scanner, labels, cam.width, cam.height, s.frame)
                        .outcomes);
            }
            pipeline::ScanEvaluator one(config);
            one.add_frame(fe);
            const auto r = one.result();
            caption = std::to_string(s.columns.size()) + " beams; boundary error mean " +
                      fixed(r.boundary_px.mean, 1) + " px, median " +
                      fixed(r.boundary_px.median, 1) + " px; range error mean " +
                      fixed(100 * r.range_m.mean, 1) + " cm; " + std::to_string(r.boundary_missed) +
                      " rays missed.";
        }
        if (shown.count(i)) {
            const std::string image = "frames/" + io::frame_file_name(s.frame, ".jpg");
            if (bgr.empty()) bgr = io::load_frame_image(dataset, rec);
            io::write_atomic_with(o.out / image, [&](const fs::path& tmp) {
                if (!cv::imwrite(tmp.string(), bgr, {cv::IMWRITE_JPEG_QUALITY, 88}))
                    throw Error(tmp.string(), 0, "cannot write the JPEG");
            });
            const std::span<const float> true_rows =
                truth ? std::span<const float>(truth->boundary_row) : std::span<const float>();
            c.frames.push_back({s.frame, s.scan.stamp,
                                io::svg_boundary_overlay(image, cam.width, cam.height,
                                                         truth ? std::span<const int>(all_columns)
                                                               : std::span<const int>(),
                                                         true_rows, s.columns, s.boundary),
                                io::svg_scan(s.scan, 360), caption});
        }
        progress.tick();
    }
    progress.finish();
    ReportSummary summary;
    summary.result = evaluator.result();
    if (summary.result.frames == 0)
        throw Error(scans_path.string(), 0, "no scanned frame has ground truth (mask or truth)");

    c.title = "monoscan report: " +
              (dataset.info.name.empty() ? o.dataset.filename().string() : dataset.info.name);
    c.facts = {{"dataset", o.dataset.string() + " (" + dataset.info.source + ", " +
                               std::to_string(dataset.frames.size()) + " frames)"},
               {"scans", scans_path.string() + " (" + std::to_string(n) + " scans)"},
               {"range_max", fixed(dataset.info.range_max_m, 2) + " m"}};
    c.paper_name = "PixelLaser (test set B)";
    c.metrics = metrics(summary.result);
    c.histograms = histograms(summary.result);
    add_error_groups(summary.result, c);
    c.trajectory = trajectory(o, dataset);
    c.notes = {
        std::string("The numbers are those of 'monoscan eval --json' on the same dataset and "
                    "scans (the same evaluator and settings).") +
            (scanner ? " Patch accuracy: eval --model's, with the same model."
                     : " Patch accuracy needs the model (report --model, as eval --model)."),
        "The paper's figures are for its own images (test set B, 28 images); they are "
        "beside ours for scale, not as a like-for-like comparison."};
    summary.frames_shown = static_cast<int>(c.frames.size());
    io::write_html_report(o.out, c);
    summary.index = o.out / "index.html";
    return summary;
}

}  // namespace report_detail

ReportSummary write_report(const ReportOptions& options, bool quiet) {
    return report_detail::write_report_impl(options, quiet);
}

}  // namespace monoscan::cli
