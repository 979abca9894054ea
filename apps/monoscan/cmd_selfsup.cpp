// `monoscan selfsup`: run a dataset online as a robot would with Maier et al.'s self-supervised
// classifiers (docs/selfsup.md): labels from the range sensor, I_p per frame, scans, retraining.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "classify/pixel_confusion.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"
#include "io/images.hpp"
#include "io/ply_points.hpp"
#include "io/probability_picture.hpp"
#include "io/progress.hpp"
#include "io/scans_jsonl.hpp"
#include "pipeline/selfsup_online.hpp"

namespace monoscan::cli {

namespace {
namespace fs = std::filesystem;

struct SelfSupOptions {
    fs::path dataset, out;
    std::string labels = "auto", frames;
    int pictures_every = 1;
    int relax_iterations = 100, max_patches = 300;
    bool no_retrain = false;
};

nlohmann::json confusion_json(const classify::PixelConfusion& c) {
    const auto r = c.rates();
    return {
        {"pixel_confusion", {{c.counts[0][0], c.counts[0][1]}, {c.counts[1][0], c.counts[1][1]}}},
        {"pixel_confusion_rates", {{r[0][0], r[0][1]}, {r[1][0], r[1][1]}}},
        {"pixel_accuracy", c.accuracy()},
        {"unscored_pixels", c.unscored}};
}

void run_selfsup(const SelfSupOptions& o, bool quiet) {
    const io::Dataset ds = io::read_dataset(o.dataset);
    const CameraModel& cam = ds.info.camera;
    std::string labels = o.labels;
    if (labels == "auto") labels = fs::is_directory(ds.root / "sweeps") ? "sweep" : "depth";
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(ds.frames.size()));
    pipeline::SelfSupConfig cfg;
    cfg.classifier.relaxation.max_iterations = o.relax_iterations;
    cfg.retrain_on_change = !o.no_retrain;
    cfg.classifier.texture.max_patches_per_class = o.max_patches;
    cfg.scan.range_min_m = ds.info.range_min_m;
    cfg.scan.range_max_m = ds.info.range_max_m;
    pipeline::SelfSupRunner runner(cfg, cam);

    // The range sensor: the frame's sweep, depth image or mask, as --labels says.
    const pipeline::LabelSource source = [&](int i) -> std::optional<selfsup::ImageLabels> {
        const io::FrameRecord& rec = ds.frames[static_cast<std::size_t>(i)];
        if (labels == "sweep") {
            const fs::path ply = ds.root / "sweeps" / io::frame_file_name(i, ".ply");
            if (!fs::exists(ply)) return std::nullopt;
            return selfsup::labels_from_points(io::read_ply_points(ply), cam);
        }
        if (labels == "depth") {
            if (rec.depth.empty()) return std::nullopt;
            return selfsup::labels_from_depth(
                io::read_depth(ds.resolve(rec.depth), cam.width, cam.height), ds.info.depth_scale_m,
                cam);
        }
        if (rec.mask.empty()) return std::nullopt;
        selfsup::ImageLabels l;
        l.ground.status = selfsup::GroundStatus::kOk;
        l.mask = io::read_mask(ds.resolve(rec.mask), cam.width, cam.height);
        return l;
    };

    std::vector<io::ScanRecord> records;
    std::string log;
    classify::PixelConfusion colour, texture, mean, combined, output;
    int scored = 0, retrainings = 0, camera_frames = 0;
    double ms_total = 0;
    io::Progress progress("selfsup", static_cast<std::size_t>(last - first), quiet);
    for (int i = first; i < last; ++i) {
        const io::FrameRecord& rec = ds.frames[static_cast<std::size_t>(i)];
        const cv::Mat bgr = io::read_color_image(ds.resolve(rec.image), cam.width, cam.height);
        const auto t0 = std::chrono::steady_clock::now();
        const pipeline::SelfSupFrame f = runner.step(i, bgr, rec.stamp, source);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        if (f.trained_here || !f.event.empty()) {
            nlohmann::json j{
                {"frame", i},
                {"event", f.event},
                {"model_updated", f.model_updated},
                {"correlation",
                 std::isnan(f.correlation) ? nlohmann::json() : nlohmann::json(f.correlation)}};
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
            log += j.dump() + "\n";
            retrainings += f.model_updated;
        }
        // Score every frame the model was not trained on, against the dataset's mask.
        if (f.mode == pipeline::FrameMode::kCamera) {
            ++camera_frames;
            ms_total += ms;
        }
        // The classifiers are scored whenever there is a model, even while the range sensor
        // decides (a floor judged unlearnable still gets its Table I row).
        if (!f.images.relaxed.empty()) {
            if (!f.trained_here && !rec.mask.empty()) {
                const Mask truth = io::read_mask(ds.resolve(rec.mask), cam.width, cam.height);
                colour.add(f.images.colour, truth);
                texture.add(f.images.texture, truth);
                mean.add(f.images.mean, truth);
                combined.add(f.images.relaxed, truth);
                ++scored;
            }
        }
        if (!f.trained_here && !rec.mask.empty())
            output.add(f.probability, io::read_mask(ds.resolve(rec.mask), cam.width, cam.height));
        io::ScanRecord sr;
        sr.frame = i;
        sr.scan = f.scan;
        sr.columns = f.columns;
        sr.boundary = f.rows;
        records.push_back(sr);
        if (o.pictures_every > 0 && (i - first) % o.pictures_every == 0)
            io::write_image_atomic(o.out / "ip" / io::frame_file_name(i, ".png"),
                                   io::probability_picture(bgr, f.probability));
        progress.tick();
    }
    progress.finish();
    io::write_scans_jsonl(o.out / "scans.jsonl", records);
    io::write_file_atomic(o.out / "retraining.jsonl", log);
    nlohmann::json m = confusion_json(output);
    m["confusion_labels"] = {"traversable", "obstacle"};
    m["labels"] = labels;
    m["frames"] = last - first;
    m["camera_frames"] = camera_frames;
    m["scored_frames"] = scored;
    m["trainings"] = retrainings;
    m["ms_per_camera_frame"] = camera_frames ? ms_total / camera_frames : 0.0;
    m["classifiers"] = {{"colour", confusion_json(colour)},
                        {"texture", confusion_json(texture)},
                        {"mean", confusion_json(mean)},
                        {"combined", confusion_json(combined)}};
    io::write_file_atomic(o.out / "metrics.json", m.dump(2) + "\n");
    std::cout << "selfsup: " << last - first << " frames (" << camera_frames << " from the camera, "
              << retrainings << " trainings), pixel accuracy " << output.accuracy() << " -> "
              << o.out.string() << "\n";
}

}  // namespace

void register_selfsup(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "selfsup",
        "run a dataset online with self-supervised colour/texture classifiers trained "
        "from the range sensor (scans.jsonl, ip/, retraining.jsonl, metrics.json)");
    auto o = std::make_shared<SelfSupOptions>();
    cmd->add_option("--dataset", o->dataset, "dataset folder")->required();
    cmd->add_option("--out", o->out, "output folder")->required();
    cmd->add_option("--labels", o->labels,
                    "training labels: sweep (sweeps/NNNNNN.ply), depth, mask, or auto (sweep "
                    "when the dataset has sweeps/, else depth)")
        ->capture_default_str()
        ->check(CLI::IsMember({"auto", "sweep", "depth", "mask"}));
    cmd->add_option("--frames", o->frames, "frames A:B (default: all)");
    cmd->add_option("--pictures-every", o->pictures_every,
                    "write ip/<frame>.png for every n-th frame (0 = none)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--relax-iterations", o->relax_iterations,
                    "at most this many relaxation-labelling iterations (0 = none)")
        ->capture_default_str()
        ->check(CLI::Range(0, 10000));
    cmd->add_option("--max-patches", o->max_patches,
                    "training patches per class for the SVM (larger classes are subsampled)")
        ->capture_default_str()
        ->check(CLI::Range(10, 100000));
    cmd->add_flag("--no-retrain", o->no_retrain,
                  "train once, from the first frame with usable labels (no retraining trigger)");
    cmd->callback([o, &global] { run_selfsup(*o, global.quiet); });
}

}  // namespace monoscan::cli
