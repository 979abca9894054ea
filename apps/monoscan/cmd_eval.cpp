// `monoscan eval`: PixelLaser's accuracy metrics of scans against a dataset's ground truth

#include <cstddef>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "camera/omni.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "eval_jobs.hpp"
#include "io/atomic_file.hpp"
#include "io/eval_pictures.hpp"
#include "io/metrics_json.hpp"
#include "io/pixellaser_model.hpp"
#include "io/scan_sequence.hpp"
#include "io/scans_jsonl.hpp"
#include "io/selfsup_model.hpp"
#include "jobs.hpp"
#include "pipeline/evaluation.hpp"
#include "pipeline/frame_truth.hpp"
#include "scan/gp_range.hpp"
#include "selfsup_jobs.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;

EvalReport run_eval(const EvalOptions& o, bool quiet) {
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const auto [first, last] =
        io::parse_frame_range(o.frames, static_cast<int>(dataset.frames.size()));
    const fs::path scans_path = o.scans / "scans.jsonl";
    if (!fs::exists(scans_path))
        throw Error(scans_path.string(), 0, "no such file (run 'monoscan scan' first)");
    const std::string scans_file = scans_path.string();
    std::vector<io::ScanRecord> scans = io::read_scans_jsonl(scans_path);
    io::check_scans_match_dataset(o.scans, scans, dataset);  // another dataset's scans: refused
    std::erase_if(scans,
                  [&](const io::ScanRecord& s) { return s.frame < first || s.frame >= last; });
    const CameraModel& cam = dataset.info.camera;
    // An omnidirectional dataset's scans (a GP model's, Plagemann et al.) have a beam per
    // panorama column and its truth is per panorama column: scored for range only.
    const int panorama_width =
        dataset.info.omni ? camera::OmniUnwarper(*dataset.info.omni).size().width : 0;
    if (panorama_width > 0 && !o.model.empty())
        throw UsageError("--model: an omnidirectional dataset's scans are scored for range only");
    const bool pictures = o.pictures && panorama_width == 0;  // overlays need image columns
    // Every check before any work.
    check_scans_fit_dataset(scans, dataset, o.dataset, panorama_width, scans_file);
    // With the model, each frame is scanned again with the scans' beam count, so that its
    // patches are classified in the frame's own state (floor references), as the scan was.
    std::optional<pipeline::PixelLaserModel> model;
    const bool selfsup = !o.model.empty() && io::is_selfsup_model_file(o.model);  // per pixel
    if (!o.model.empty() && !selfsup) model = io::load_pixellaser_model(o.model);
    EvalReport report;
    report.json_path = o.json.empty() ? o.scans / "metrics.json" : o.json;
    report.picture_dir = o.json.empty() ? o.scans : o.json.parent_path();
    // Every frame's labels and patches first: a bad file stops eval before it writes anything.
    const std::vector<FrameEval> frames =
        evaluate_frames(dataset, scans, panorama_width, model, o.model, quiet);

    pipeline::EvaluationConfig config;
    config.range_max_m = dataset.info.range_max_m;
    config.missed_row_px = pipeline::search_region_top(cam);
    pipeline::ScanEvaluator evaluator(config);
    scan::RangeErrorStats range_stats;  // Plagemann V-A's RMSE and the sigmas' calibration
    for (std::size_t k = 0; k < scans.size(); ++k) {  // in frame order: the same sums each run
        if (!frames[k].scored) continue;
        const io::ScanRecord& s = scans[k];
        const auto& truth = frames[k].truth.columns;
        std::vector<float> true_per_beam;
        for (const int c : s.columns)
            true_per_beam.push_back(truth.floor_range_m.at(static_cast<std::size_t>(c)));
        range_stats.add(s.scan, true_per_beam, config.range_max_m);
        try {
            evaluator.add_frame({s.columns, s.boundary, s.raw_boundary, s.scan.ranges,
                                 truth.boundary_row, truth.floor_range_m, truth.thin});
        } catch (const std::invalid_argument& e) {
            throw Error(scans_file, s.line, "frame " + std::to_string(s.frame) + ": " + e.what());
        }
        evaluator.add_patches(frames[k].patches);
    }
    report.result = evaluator.result();
    if (report.result.frames == 0)
        throw Error(scans_file, 0,
                    "no scanned frame in the selection has ground truth (for frames "
                    "without it, scan --pictures shows what was found)");
    if (pictures)
        write_eval_overlays(
            report.picture_dir, dataset, scans, [&](std::size_t k) { return frames[k].scored; },
            [&](std::size_t k, const cv::Mat& image) {
                return io::eval_overlay(image, frames[k].truth.columns.boundary_row,
                                        scans[k].columns, scans[k].boundary, frames[k].wrong);
            });
    report.metrics = io::metrics_json(report.result, config, dataset.root, o.scans);
    add_range_metrics(report.metrics, range_stats);  // Plagemann V-A's RMSE, the sigmas
    std::vector<int> scanned;
    for (const auto& s : scans) scanned.push_back(s.frame);
    if (selfsup) report.metrics.update(selfsup_pixel_metrics(o.model, dataset, scanned, quiet));
    io::write_file_atomic(report.json_path, report.metrics.dump(2) + "\n");
    if (pictures) io::write_error_histograms(report.result, report.picture_dir);
    return report;
}

void register_eval(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "eval",
        "boundary, range and patch metrics against ground truth, with histograms and "
        "overlays (PixelLaser 3.1-3.3)");
    auto o = std::make_shared<EvalOptions>();
    cmd->add_option("--dataset", o->dataset, "dataset folder with masks or truth")->required();
    cmd->add_option("--scans", o->scans, "folder written by 'monoscan scan'")->required();
    cmd->add_option("--model", o->model,
                    "the model the scans were made with: also classify PixelLaser 2.1's patch "
                    "sample of each frame (patch accuracy and confusion; scans each frame again); "
                    "a selfsup model: pixel_confusion and pixel_accuracy of its I_p");
    cmd->add_option("--frames", o->frames, "frames A:B to evaluate (default: all scanned)");
    cmd->add_option("--json", o->json, "metrics file (default: <scans>/metrics.json)");
    auto no_pictures = std::make_shared<bool>(false);
    cmd->add_flag("--no-pictures", *no_pictures, "skip the histograms and overlays");
    cmd->callback([o, no_pictures, &global] {
        o->pictures = !*no_pictures;
        const EvalReport r = run_eval(*o, global.quiet);
        print_metrics(std::cout, r.metrics);
        std::cout << "metrics -> " << r.json_path.string() << "\n";
    });
}

}  // namespace monoscan::cli
