#include "selfsup_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/frame_labels.hpp"
#include "io/images.hpp"
#include "io/ply_points.hpp"
#include "io/progress.hpp"
#include "io/scans_jsonl.hpp"
#include "io/selfsup_model.hpp"
#include "selfsup/ground_labels.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;

void add_train_selfsup_options(CLI::App* cmd, SelfSupTrainFlags& flags) {
    cmd->add_option("--labels", flags.labels,
                    "--method selfsup: training labels from sweep (sweeps/NNNNNN.ply), depth (the "
                    "depth image), mask (the mask file) or truth (the mask, else the truth "
                    "CSV's boundary); auto: sweep when the dataset has sweeps/, else depth")
        ->capture_default_str()
        ->check(CLI::IsMember({"auto", "sweep", "depth", "mask", "truth"}));
    cmd->add_option("--classifier", flags.classifier,
                    "--method selfsup: what the model's I_p is: colour (IV-B.2), texture "
                    "(IV-B.3) or fused (their mean, relaxed: IV-C)")
        ->capture_default_str()
        ->check(CLI::IsMember({"colour", "texture", "fused"}));
}

std::string resolve_label_kind(const io::Dataset& ds, const std::string& labels) {
    if (labels != "auto") return labels;
    return fs::is_directory(ds.root / "sweeps") ? "sweep" : "depth";
}

namespace {

// Truth CSV only: floor below the true boundary, obstacle in the 16 rows above it (the object
// the boundary's foot belongs to), the rest unknown (beyond an obstacle nothing is known).
Mask mask_from_columns(const pipeline::ColumnReference& columns, int width, int height) {
    Mask m(width, height, Mask::kUnknown);
    for (int u = 0; u < width; ++u) {
        const float b = columns.boundary_row.at(static_cast<std::size_t>(u));
        if (std::isnan(b)) continue;
        const int row = static_cast<int>(std::lround(b));
        for (int v = std::max(0, row - 16); v < height; ++v)
            m.at(v, u) = v > row ? Mask::kTraversable : Mask::kObstacle;
    }
    return m;
}

}  // namespace

pipeline::LabelSource make_label_source(const io::Dataset& ds, const std::string& kind) {
    return [&ds, kind](int i) -> std::optional<selfsup::ImageLabels> {
        const CameraModel& cam = ds.info.camera;
        const io::FrameRecord& rec = ds.frames[static_cast<std::size_t>(i)];
        if (kind == "sweep") {
            const fs::path ply = ds.root / "sweeps" / io::frame_file_name(i, ".ply");
            if (!fs::exists(ply)) return std::nullopt;
            return selfsup::labels_from_points(io::read_ply_points(ply), cam);
        }
        if (kind == "depth") {
            if (rec.depth.empty()) return std::nullopt;
            return selfsup::labels_from_depth(
                io::read_depth(ds.resolve(rec.depth), cam.width, cam.height), ds.info.depth_scale_m,
                cam);
        }
        selfsup::ImageLabels l;
        l.ground.status = selfsup::GroundStatus::kOk;
        if (kind == "truth" && rec.mask.empty()) {
            const pipeline::FrameTruth t = io::load_frame_labels(ds, rec);
            if (!t.known) return std::nullopt;
            l.mask = mask_from_columns(t.columns, cam.width, cam.height);
            return l;
        }
        if (rec.mask.empty()) return std::nullopt;
        l.mask = io::read_mask(ds.resolve(rec.mask), cam.width, cam.height);
        return l;
    };
}

nlohmann::json confusion_json(const classify::PixelConfusion& c) {
    const auto r = c.rates();
    return {
        {"pixel_confusion", {{c.counts[0][0], c.counts[0][1]}, {c.counts[1][0], c.counts[1][1]}}},
        {"pixel_confusion_rates", {{r[0][0], r[0][1]}, {r[1][0], r[1][1]}}},
        {"pixel_accuracy", c.accuracy()},
        {"unscored_pixels", c.unscored}};
}

nlohmann::json classifiers_json(const pipeline::SelfSupPixelScores& s) {
    return {{"colour", confusion_json(s.colour)},
            {"texture", confusion_json(s.texture)},
            {"mean", confusion_json(s.mean)},
            {"combined", confusion_json(s.combined)}};
}

void SelfSupRunTally::add_scored(const pipeline::SelfSupFrame& f, const Mask& truth) {
    if (!f.images.relaxed.empty()) {
        scores.add_stages(f.images, truth);
        ++scored;
    }
    scores.output.add(f.probability, truth);
}

nlohmann::json selfsup_run_metrics(const SelfSupRunTally& t, const std::string& labels,
                                   int frames) {
    nlohmann::json m = confusion_json(t.scores.output);
    m["confusion_labels"] = {"traversable", "obstacle"};
    m["labels"] = labels;
    m["frames"] = frames;
    m["camera_frames"] = t.camera_frames;
    m["scored_frames"] = t.scored;
    m["trainings"] = t.retrainings;
    m["ms_per_camera_frame"] = t.camera_frames ? t.ms_total / t.camera_frames : 0.0;
    m["classifiers"] = classifiers_json(t.scores);
    return m;
}

nlohmann::json training_event_json(int frame, const pipeline::SelfSupFrame& f) {
    nlohmann::json j{{"frame", frame},
                     {"event", f.event},
                     {"model_updated", f.model_updated},
                     {"correlation", std::isnan(f.correlation) ? nlohmann::json()
                                                               : nlohmann::json(f.correlation)}};
    if (f.train) {
        j["training_error"] = f.train->training_error;
        j["learnable"] = f.train->learnable;
        j["svm"] = {{"traversable_patches", f.train->texture.traversable_patches},
                    {"obstacle_patches", f.train->texture.obstacle_patches},
                    {"C", f.train->texture.c},
                    {"gamma", f.train->texture.gamma},
                    {"cv_accuracy", f.train->texture.cv_accuracy},
                    {"support_vectors", f.train->texture.support_vectors}};
    }
    return j;
}

bool train_selfsup(const CLI::App& cmd, const TrainOptions& o, const SelfSupTrainFlags& flags,
                   bool /*quiet: training shows no progress bar*/) {
    if (o.method != "selfsup") {
        if (cmd.count("--labels") || cmd.count("--classifier"))
            throw UsageError("--labels and --classifier need --method selfsup");
        return false;
    }
    const io::Dataset ds = io::read_dataset(o.dataset);
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(ds.frames.size()));
    const std::string kind = resolve_label_kind(ds, flags.labels);
    const pipeline::LabelSource source = make_label_source(ds, kind);
    io::SelfSupModel model;
    model.classifier = pipeline::parse_selfsup_output(flags.classifier);
    classify::FusedClassifier classifier(model.config);
    // Maier et al. IV-B.1: the first frame of the selection whose range labels train a model.
    std::string first_problem;
    int trained = -1;
    for (int i = first; i < last && trained < 0; ++i) {
        const io::FrameRecord& rec = ds.frames[static_cast<std::size_t>(i)];
        std::string problem;
        const std::optional<selfsup::ImageLabels> labels = source(i);
        if (!labels) {
            problem = "no " + kind + " labels";
        } else if (!labels->ground.ok()) {
            problem = "no ground plane: " + labels->ground.reason;
        } else {
            const cv::Mat bgr = io::read_color_image(ds.resolve(rec.image), ds.info.camera.width,
                                                     ds.info.camera.height);
            model.report = classifier.train(bgr, labels->mask);
            if (model.report.status.ok)
                trained = i;
            else
                problem = "cannot train: " + model.report.status.reason;
        }
        if (first_problem.empty() && !problem.empty())
            first_problem = "frame " + std::to_string(i) + ": " + problem;
    }
    if (trained < 0)
        throw Error((ds.root / "frames.csv").string(), 0,
                    "no frame of " + std::to_string(first) + ":" + std::to_string(last) +
                        " trains a self-supervised model (first: " + first_problem + ")");
    model.parts = classifier.parts();
    model.image_width = ds.info.camera.width;
    model.image_height = ds.info.camera.height;
    fs::path folder = fs::absolute(o.dataset).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();
    model.training_dataset = folder.filename().string();  // no path of this machine
    model.training_frame = trained;
    model.labels = kind;
    io::write_selfsup_model(o.out, model);
    const auto& r = model.report;
    std::cout << "trained selfsup (" << flags.classifier << ", labels " << kind << ") on frame "
              << trained << ": " << r.texture.traversable_patches << " traversable + "
              << r.texture.obstacle_patches << " obstacle patches, " << r.texture.support_vectors
              << " support vectors, training-frame error " << r.training_error << " -> "
              << o.out.string() << "\n";
    if (!r.learnable)
        std::cerr << "warning: this floor cannot be learned from these labels (training-frame "
                     "error "
                  << r.training_error << " > " << model.config.max_training_error
                  << "; Maier et al. V-D): a robot would use the range sensor alone\n";
    return true;
}

namespace {

pipeline::SelfSupScanner make_selfsup_scanner(const fs::path& model_path, const io::Dataset& ds,
                                              int beams) {
    const io::SelfSupModel m = io::read_selfsup_model(model_path);
    scan::ScanConfig sc;
    sc.range_min_m = ds.info.range_min_m;
    sc.range_max_m = ds.info.range_max_m;
    try {
        return pipeline::SelfSupScanner(m.parts, m.config, m.classifier, ds.info.camera, sc, beams);
    } catch (const std::invalid_argument& e) {
        throw Error(model_path.string(), 0, e.what());
    }
}

}  // namespace

void run_selfsup_scan(const fs::path& model, const fs::path& dataset, const std::string& frames,
                      int beams, const fs::path& out_dir, bool quiet) {
    const io::Dataset ds = io::read_dataset(dataset);
    const auto [first, last] = io::parse_frame_range(frames, static_cast<int>(ds.frames.size()));
    pipeline::SelfSupScanner scanner = make_selfsup_scanner(model, ds, beams);
    std::vector<io::ScanRecord> records;
    io::Progress progress("scan", static_cast<std::size_t>(last - first), quiet);
    for (int i = first; i < last; ++i) {
        const io::FrameRecord& rec = ds.frames[static_cast<std::size_t>(i)];
        const cv::Mat bgr = io::read_color_image(ds.resolve(rec.image), ds.info.camera.width,
                                                 ds.info.camera.height);
        pipeline::SelfSupScanner::Result r = scanner.scan(bgr, rec.stamp);
        io::ScanRecord sr;
        sr.frame = i;
        sr.scan = std::move(r.scan.scan);
        sr.columns = std::move(r.scan.columns);
        sr.boundary = std::move(r.scan.rows);
        records.push_back(std::move(sr));
        progress.tick();
    }
    progress.finish();
    io::write_scans_jsonl(out_dir / "scans.jsonl", records);
}

nlohmann::json selfsup_pixel_metrics(const fs::path& model, const io::Dataset& ds,
                                     const std::vector<int>& frames, bool quiet) {
    pipeline::SelfSupScanner scanner = make_selfsup_scanner(model, ds, 0);
    pipeline::SelfSupPixelScores scores;
    int scored = 0;
    io::Progress progress("pixels", frames.size(), quiet);
    for (const int i : frames) {
        const io::FrameRecord& rec = ds.frames[static_cast<std::size_t>(i)];
        progress.tick();
        if (rec.mask.empty()) continue;
        const CameraModel& cam = ds.info.camera;
        const Mask truth = io::read_mask(ds.resolve(rec.mask), cam.width, cam.height);
        scores.add(scanner.scan(io::read_color_image(ds.resolve(rec.image), cam.width, cam.height),
                                rec.stamp),
                   truth);
        ++scored;
    }
    progress.finish();
    nlohmann::json j = confusion_json(scores.output);
    j["pixel_frames"] = scored;
    j["classifier"] = pipeline::to_string(io::read_selfsup_model(model).classifier);
    j["classifiers"] = classifiers_json(scores);
    return j;
}

}  // namespace monoscan::cli
