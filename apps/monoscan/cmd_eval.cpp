// `monoscan eval`: PixelLaser's accuracy metrics of scans against a dataset's ground truth

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "pixellaser_jobs.hpp"

namespace monoscan::cli {

void register_eval(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "eval",
        "boundary, range and patch metrics against ground truth, with histograms and "
        "overlays (PixelLaser 3.1-3.3)");
    auto o = std::make_shared<EvalOptions>();
    cmd->add_option("--dataset", o->dataset, "dataset folder with masks or truth")->required();
    cmd->add_option("--scans", o->scans, "folder written by 'monoscan scan'")->required();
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
