// `monoscan flood`: training-free range scans (Taylor et al., "Visual SLAM with cheap
// cameras" 5): floor by Canny edges and a floating flood fill, its boundary per column, the
// scan, and the frame's wall segments. Writes what `monoscan scan` writes (scans.jsonl,
// scans.carmen), so eval, map and localize take its scans, plus walls.jsonl. `monoscan scan
// --method flood` dispatches here (scan_dispatch.cpp; docs/flood.md).

#include <memory>

#include "commands.hpp"
#include "flood_jobs.hpp"

namespace monoscan::cli {

void register_flood(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "flood",
        "training-free range scans: Canny edges + flood fill floor (scans.jsonl, "
        "scans.carmen, walls.jsonl)");
    auto o = std::make_shared<FloodOptions>();
    cmd->add_option("--dataset", o->dataset, "dataset folder")->required();
    cmd->add_option("--frames", o->frames, "frames A:B to scan (default: all)");
    cmd->add_option("--columns", o->columns, "beams per scan: N or all")->capture_default_str();
    cmd->add_option("--out", o->out, "output folder")->required();
    cmd->add_option("--cell", o->cell_m,
                    "grid cell, metres: ranges beyond where one pixel spans more are +inf")
        ->capture_default_str()
        ->check(greater_than(0));
    cmd->add_option("--fill-range", o->fill_range,
                    "smallest floating range of the flood fill, levels between neighbours (it "
                    "grows with the floor patch's texture)")
        ->capture_default_str()
        ->check(in_range(0.01, 255));
    cmd->add_option("--fill-factor", o->fill_factor,
                    "floating range as a multiple of the floor patch's median neighbour step")
        ->capture_default_str()
        ->check(in_range(0, 100));
    cmd->add_option("--blur", o->blur_px, "box blur before edges and fill, pixels (1 = none)")
        ->capture_default_str()
        ->check(CLI::Range(1, 15));
    cmd->add_option("--min-wall", o->min_wall_m, "shortest wall segment kept, metres")
        ->capture_default_str()
        ->check(at_least(0));
    cmd->add_flag("--pictures", o->pictures,
                  "also write pictures/<frame>.png: the boundary over the image and the scan");
    cmd->callback([o, &global] { run_flood(*o, global.quiet); });
}

}  // namespace monoscan::cli
