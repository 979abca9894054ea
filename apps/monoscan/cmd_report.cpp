// `monoscan report`: a static HTML report of scans against a dataset's ground truth (metrics
// beside PixelLaser's, error histograms, where the error comes from, a frame viewer, the
// trajectory over the map), in one folder that opens without network or server.

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "report_data.hpp"

namespace monoscan::cli {

void register_report(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "report",
        "a static HTML report (index.html) of scans against ground truth: metrics beside "
        "PixelLaser's, histograms, error sources, a frame viewer, the trajectory");
    auto o = std::make_shared<ReportOptions>();
    cmd->add_option("--dataset", o->dataset, "dataset folder with masks or truth")->required();
    cmd->add_option("--scans", o->scans, "folder written by 'monoscan scan' (scans.jsonl)")
        ->required();
    cmd->add_option("--slam", o->slam,
                    "trajectory CSV (index,stamp,x,y,theta) of localize or slam, drawn beside "
                    "the dataset's true poses");
    cmd->add_option("--map", o->map, "map_server YAML drawn under the trajectories");
    cmd->add_option("--model", o->model,
                    "the model the scans were made with: also PixelLaser 2.1's patch accuracy "
                    "(as eval --model; scans each frame again)");
    cmd->add_option("--out", o->out, "report folder")->capture_default_str();
    cmd->add_option("--max-frames", o->max_frames,
                    "frames in the viewer, evenly spread over the scans")
        ->capture_default_str()
        ->check(at_least(1));
    cmd->callback([o, &global] {
        if (!o->map.empty() && o->slam.empty())
            throw UsageError("--map needs --slam (the map is drawn under the trajectory)");
        const ReportSummary s = write_report(*o, global.quiet);
        std::cout << "report: " << s.result.frames << " frames scored, " << s.frames_shown
                  << " in the viewer; boundary error mean " << s.result.boundary_px.mean
                  << " px, range error mean " << 100 * s.result.range_m.mean << " cm\n"
                  << "report -> " << s.index.string() << "\n";
    });
}

}  // namespace monoscan::cli
