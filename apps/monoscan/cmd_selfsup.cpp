// `monoscan selfsup`: run a dataset online as a robot would with Maier et al.'s self-supervised
// classifiers (docs/selfsup.md): labels from the range sensor, I_p per frame, scans, retraining,
// and with --grid the bird's-eye occupancy grid and a plan on it (IV-E).

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"
#include "io/images.hpp"
#include "io/probability_picture.hpp"
#include "io/progress.hpp"
#include "io/scans_jsonl.hpp"
#include "pipeline/selfsup_online.hpp"
#include "selfsup_grid.hpp"
#include "selfsup_jobs.hpp"

namespace monoscan::cli {

namespace {
namespace fs = std::filesystem;

struct SelfSupOptions {
    fs::path dataset, out;
    std::string labels = "auto", frames, world;
    int pictures_every = 1;
    double grid_range_m = 4.0;
    int relax_iterations = 100, max_patches = 300;
    bool no_retrain = false, grid = false;
};

void run_selfsup(const SelfSupOptions& o, bool quiet) {
    const io::Dataset ds = io::read_dataset(o.dataset);
    const CameraModel& cam = ds.info.camera;
    const std::string labels = resolve_label_kind(ds, o.labels);
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(ds.frames.size()));
    pipeline::SelfSupConfig cfg;
    cfg.classifier.relaxation.max_iterations = o.relax_iterations;
    cfg.retrain_on_change = !o.no_retrain;
    cfg.classifier.texture.max_patches_per_class = o.max_patches;
    cfg.scan.range_min_m = ds.info.range_min_m;
    cfg.scan.range_max_m = ds.info.range_max_m;
    pipeline::SelfSupRunner runner(cfg, cam);
    const pipeline::LabelSource source = make_label_source(ds, labels);  // the range sensor
    std::optional<SelfSupGridOutput> grid;
    if (o.grid) grid.emplace(ds, o.world, o.grid_range_m);

    std::vector<io::ScanRecord> records;
    std::string log;
    SelfSupRunTally tally;  // for metrics.json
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
            log += training_event_json(i, f).dump() + "\n";
            tally.retrainings += f.model_updated;
        }
        if (f.mode == pipeline::FrameMode::kCamera) {
            ++tally.camera_frames;
            tally.ms_total += ms;
        }
        // Every frame the model was not trained on is scored against the dataset's mask; the
        // classifiers whenever there is a model, even while the range sensor decides (a floor
        // judged unlearnable still gets its Table I row).
        if (!f.trained_here && !rec.mask.empty())
            tally.add_scored(f, io::read_mask(ds.resolve(rec.mask), cam.width, cam.height));
        if (grid) grid->add(rec, f.probability);
        // No confidence (that rates the kNN scanner): map, localize and slam keep every scan.
        records.push_back({i, f.scan, f.columns, f.rows, {}, {}});
        if (o.pictures_every > 0 && (i - first) % o.pictures_every == 0)
            io::write_image_atomic(o.out / "ip" / io::frame_file_name(i, ".png"),
                                   io::probability_picture(bgr, f.probability));
        progress.tick();
    }
    progress.finish();
    io::write_scans_jsonl(o.out / "scans.jsonl", records);
    io::write_file_atomic(o.out / "retraining.jsonl", log);
    nlohmann::json m = selfsup_run_metrics(tally, labels, last - first);
    if (grid) m["grid"] = grid->write(o.out);
    io::write_file_atomic(o.out / "metrics.json", m.dump(2) + "\n");
    std::cout << "selfsup: " << last - first << " frames (" << tally.camera_frames
              << " from the camera, " << tally.retrainings << " trainings), pixel accuracy "
              << tally.scores.output.accuracy() << " -> " << o.out.string() << "\n";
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
                    "training labels: sweep (sweeps/NNNNNN.ply), depth, mask, truth (the mask, "
                    "else the truth CSV), or auto (sweep when the dataset has sweeps/, else depth)")
        ->capture_default_str()
        ->check(CLI::IsMember({"auto", "sweep", "depth", "mask", "truth"}));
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
    cmd->add_flag("--grid", o->grid,
                  "also the bird's-eye occupancy grid of every frame's I_p at its pose "
                  "(grid.yaml/.pgm) and an A* plan ahead from the last frame (grid_plan.png)");
    cmd->add_option("--grid-range", o->grid_range_m,
                    "with --grid: how far ahead of the robot the local grid reaches, metres")
        ->capture_default_str()
        ->check(CLI::Range(0.5, 50.0));
    cmd->add_option("--world", o->world,
                    "with --grid: the simulated world the dataset was rendered from (name or "
                    "file), to score each local grid against it where the camera sees");
    cmd->callback([o, &global] {
        if (!o->world.empty() && !o->grid) throw UsageError("--world needs --grid");
        run_selfsup(*o, global.quiet);
    });
}

}  // namespace monoscan::cli
