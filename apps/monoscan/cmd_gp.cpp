// `monoscan gp train|scan|eval`: range functions learned from image columns with Gaussian
// processes (Plagemann et al.; docs/gp.md). `monoscan train --method gp` dispatches here.

#include <memory>

#include "commands.hpp"
#include "gp_jobs.hpp"

namespace monoscan::cli {

void register_gp(CLI::App& app, const GlobalOptions& global) {
    auto* gp = app.add_subcommand(
        "gp", "range functions from image columns with Gaussian processes (Plagemann et al.)");
    gp->require_subcommand(1);

    auto* train = gp->add_subcommand("train", "learn a column range function from a dataset");
    auto t = std::make_shared<GpTrainOptions>();
    train->add_option("--dataset", t->dataset, "dataset folder with truth per column")->required();
    train->add_option("--frames", t->frames, "frames A:B to train on (default all)");
    train
        ->add_option("--features", t->features,
                     "edges (C5 Feature-GP), pca (C7 PCA-GP), or one edge feature alone through "
                     "a parametric fit: laws5 (C1), laws5-lmd (C2), canny (C3), canny-lmd (C4)")
        ->capture_default_str()
        ->check(CLI::IsMember({"edges", "pca", "laws5", "laws5-lmd", "canny", "canny-lmd"}));
    train->add_flag("--gbp", t->gbp, "angular smoothing of each scan (C6, C8)");
    train->add_option("--gbp-length", t->gbp_length_rad, "smoothing length scale, radians")
        ->capture_default_str()
        ->check(greater_than(0));
    train->add_option("--inducing", t->inducing, "inducing inputs of the sparse GP")
        ->capture_default_str()
        ->check(CLI::Range(2, 4000));
    train->add_option("--hyper-subset", t->hyper_subset, "columns the NLML is minimised on")
        ->capture_default_str()
        ->check(CLI::Range(10, 5000));
    train->add_option("--column-step", t->column_step, "train on every k-th column")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    train->add_option("--tune-frames", t->tune_frames, "frames the edge thresholds are tuned on")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    train
        ->add_option("--pca-row-step", t->pca_row_step,
                     "every k-th row of a PCA strip (0: 1 for panoramas, 4 for perspective)")
        ->capture_default_str()
        ->check(CLI::Range(0, 64));
    train->add_option("--pca-columns", t->pca_columns, "strips per frame the PCA is fitted on")
        ->capture_default_str()
        ->check(CLI::Range(1, 10000));
    train
        ->add_option("--exact-check", t->exact_check,
                     "also fit an exact GP on this many training columns and print how far the "
                     "sparse GP's predictions are from it on as many others")
        ->capture_default_str()
        ->check(CLI::Range(0, 4000));
    train->add_option("--out", t->out, "model file (JSON)")->required();
    train->callback([t, &global] { run_gp_train(*t, global.quiet); });

    auto* scan = gp->add_subcommand("scan", "predict a range scan per frame with a GP model");
    auto s = std::make_shared<GpScanOptions>();
    scan->add_option("--model", s->model, "model from gp train")->required();
    scan->add_option("--dataset", s->dataset, "dataset folder")->required();
    scan->add_option("--frames", s->frames, "frames A:B (default all)");
    scan->add_option("--beam-step", s->beam_step, "one beam every k columns")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    scan->add_flag("--gbp", s->gbp, "angular smoothing of each scan (C6, C8) for any GP model");
    scan->add_option("--out", s->out, "folder for scans.jsonl and scans.carmen")->required();
    scan->callback([s, &global] { run_gp_scan(*s, global.quiet); });

    auto* eval = gp->add_subcommand("eval", "range RMSE and sigma calibration of scans");
    auto e = std::make_shared<GpEvalOptions>();
    eval->add_option("--dataset", e->dataset, "dataset folder with truth per column")->required();
    eval->add_option("--scans", e->scans, "folder with scans.jsonl")->required();
    eval->add_option("--frames", e->frames, "frames A:B (default: those in scans.jsonl)");
    eval->add_option("--json", e->json, "write the metrics as JSON");
    eval->callback([e] { run_gp_eval(*e); });
}

}  // namespace monoscan::cli
