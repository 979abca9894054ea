// `monoscan demo`: the end-to-end PixelLaser job on the built-in lab world: sim -> features ->
// train -> scan -> eval, with the metrics and pictures written to one folder. It runs the same
// code as the commands (in this process).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "io/text.hpp"
#include "jobs.hpp"

namespace monoscan::cli {
namespace {

struct DemoOptions {
    std::filesystem::path out = "demo-out";
    int train_frames = 20;  ///< PixelLaser 2.1: "typically 20" training images
    int test_frames = 60;
    std::string columns = "32";
    /// "chosen": the set the feature study (PixelLaser 2.2) suggests on the training frames;
    /// "paper": the paper's six; or a list for `train --features`.
    std::string features = "chosen";
};

// Runs `monoscan sim ...` in this process through the sim command's own registration.
void run_sim_command(std::vector<std::string> args, bool quiet) {
    CLI::App app;
    GlobalOptions global;
    global.quiet = quiet;
    register_sim(app, global);
    args.insert(args.begin(), "sim");
    std::reverse(args.begin(), args.end());  // CLI11 takes the arguments in reverse order
    app.parse(args);
}

void run_demo(const DemoOptions& o, bool quiet) {
    namespace fs = std::filesystem;
    if (o.train_frames < 1 || o.test_frames < 1)
        throw UsageError("--train-frames and --test-frames must be at least 1");
    const auto t0 = std::chrono::steady_clock::now();
    const auto step = [&](const std::string& what) {
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cout << "[" << static_cast<int>(s) << " s] " << what << std::endl;
    };
    const fs::path train = o.out / "lab-train", test = o.out / "lab-test";
    // Training frames along the world's waypoints one second apart; test frames from a random
    // wander (another trajectory), as in docs/results.md.
    step("sim: " + std::to_string(o.train_frames) + " training frames (lab, waypoints)");
    run_sim_command({"--world", "lab", "--out", train.string(), "--frames",
                     std::to_string(o.train_frames), "--seed", "1", "--trajectory", "waypoints",
                     "--rate", "1", "--no-sweep", "--sheet-frames", "0"},
                    quiet);
    step("sim: " + std::to_string(o.test_frames) + " test frames (lab, random wander)");
    run_sim_command({"--world", "lab", "--out", test.string(), "--frames",
                     std::to_string(o.test_frames), "--seed", "2", "--trajectory", "wander",
                     "--rate", "2", "--no-sweep", "--sheet-frames", "0"},
                    quiet);
    TrainOptions to;
    to.features = o.features;
    if (o.features == "chosen") {
        step("features: the study on the training frames (PixelLaser 2.2)");
        FeatureStudyOptions fo;
        fo.dataset = train;
        const pipeline::FeatureStudy study = run_feature_study(fo, quiet);
        to.augment_gain = study.augment_gain;
        to.lightmap_strength = study.lightmap_strength;
        to.features = suggested_features(study);
        if (to.features.empty()) to.features = "paper";
        if (!study.search.empty()) {
            to.confirm_patches = study.search.front().confirm_patches;
            to.threshold = study.search.front().threshold;
            to.snap_radius_px = study.search.front().snap_radius_px;
            to.thin_contrast = study.search.front().thin_min_contrast;
            to.side_contrast = study.search.front().side_min_contrast;
            to.floor_rows = study.floor_reference_rows;
            to.beam_edges = study.beam_edges;
            to.grow_references = study.grow_floor_references;
        }
    }
    char threshold[32];
    std::snprintf(threshold, sizeof threshold, "%.2f", to.threshold);
    step("train on " + to.features + ", confirm " + std::to_string(to.confirm_patches) +
         ", threshold " + threshold + ", snap radius " + std::to_string(to.snap_radius_px) +
         (to.thin_contrast > 0.0 ? ", thin bars " + io::format_number(to.thin_contrast) : "") +
         (to.side_contrast > 0.0 ? ", side edges " + io::format_number(to.side_contrast) : "") +
         (to.floor_rows > 0 ? ", floor references " + std::to_string(to.floor_rows) : "") +
         (to.beam_edges ? ", beam edges" : "") +
         (to.grow_references ? ", grown floor references" : ""));
    to.dataset = train;
    to.out = o.out / "model.yaml";
    const TrainReport tr = run_train(to, quiet);
    std::cout << "  " << tr.traversable << " + " << tr.untraversable << " patches, "
              << tr.file_bytes / 1024 << " kB model\n";
    step("scan");
    ScanOptions so;
    so.model = to.out;
    so.dataset = test;
    so.columns = o.columns;
    so.out = o.out / "scans";
    const ScanReport sr = run_scan(so, quiet);
    std::cout << "  " << sr.frames << " frames, " << sr.beams << " beams, median "
              << sr.median_ms_per_frame << " ms per frame\n";
    step("eval");
    EvalOptions eo;
    eo.dataset = test;
    eo.scans = so.out;
    eo.model = to.out;
    eo.json = o.out / "metrics.json";
    const EvalReport er = run_eval(eo, quiet);
    print_metrics(std::cout, er.metrics);
    step("done: metrics, histograms and overlays in " + o.out.string());
}

}  // namespace

void register_demo(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "demo", "the end-to-end job on the built-in lab world: sim -> train -> scan -> eval");
    auto o = std::make_shared<DemoOptions>();
    cmd->add_option("--out", o->out, "output folder")
        ->capture_default_str()
        ->check(non_empty_path());
    cmd->add_option("--train-frames", o->train_frames, "training frames")
        ->capture_default_str()
        ->check(in_range(1, 100000));
    cmd->add_option("--test-frames", o->test_frames, "test frames")
        ->capture_default_str()
        ->check(in_range(1, 100000));
    cmd->add_option("--columns", o->columns, "beams per scan: N or all")
        ->capture_default_str()
        ->check(columns_check());
    cmd->add_option("--features", o->features,
                    "chosen (what the feature study suggests), paper, or a list for train")
        ->capture_default_str();
    cmd->callback([o, &global] { run_demo(*o, global.quiet); });
}

}  // namespace monoscan::cli
