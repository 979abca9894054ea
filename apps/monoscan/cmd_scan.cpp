// `monoscan scan`: turn a dataset's images into range scans with a trained model

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "io/staged_folder.hpp"
#include "pixellaser_jobs.hpp"

namespace monoscan::cli {

void register_scan(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "scan", "turn images into range scans (scans.jsonl, scans.carmen, patches.jsonl)");
    auto o = std::make_shared<ScanOptions>();
    cmd->add_option("--model", o->model, "model file from 'monoscan train'")->required();
    cmd->add_option("--dataset", o->dataset, "dataset folder")->required();
    cmd->add_option("--frames", o->frames, "frames A:B to scan (default: all)");
    cmd->add_option("--columns", o->columns, "image columns (beams) per scan: N or all")
        ->capture_default_str()
        ->check(columns_check());
    cmd->add_option("--out", o->out, "output folder")->required()->check(non_empty_path());
    cmd->add_flag("--pictures", o->pictures,
                  "also write pictures/<frame>.png: the boundary over the image and the scan "
                  "from above");
    cmd->callback([o, &global] {
        // Every output, pictures included, is staged and moved into place together
        // (docs/robustness.md): a killed run leaves the earlier scans whole.
        io::StagedFolder staged(o->out);
        ScanOptions staged_options = *o;
        staged_options.out = staged.path();
        const ScanReport r = run_scan(staged_options, global.quiet);
        staged.commit("scans.jsonl");
        std::cout << "scanned " << r.frames << " frames, " << r.beams << " beams each, median "
                  << r.median_ms_per_frame << " ms per frame -> " << o->out.string() << "\n";
    });
}

}  // namespace monoscan::cli
