#include "scan_dispatch.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "camera/omni.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "flood_jobs.hpp"
#include "gp_jobs.hpp"
#include "io/dataset.hpp"
#include "io/selfsup_model.hpp"
#include "io/staged_folder.hpp"
#include "selfsup_jobs.hpp"

namespace monoscan::cli {

void add_train_gp_options(CLI::App* cmd, TrainGpFlags& flags) {
    cmd->add_option("--gp-features", flags.features,
                    "--method gp: edges (C5 Feature-GP), pca (C7 PCA-GP), or one edge feature "
                    "through a parametric fit: laws5, laws5-lmd, canny, canny-lmd (C1-C4)")
        ->capture_default_str()
        ->check(CLI::IsMember({"edges", "pca", "laws5", "laws5-lmd", "canny", "canny-lmd"}));
    cmd->add_flag("--gbp", flags.gbp,
                  "--method gp: angular smoothing of each predicted scan (C6, C8)");
}

bool train_by_other_method(const CLI::App& cmd, const TrainOptions& o, const TrainGpFlags& flags,
                           bool quiet) {
    if (o.method != "gp") {
        if (cmd.count("--gp-features") || cmd.count("--gbp"))
            throw UsageError("--gp-features and --gbp need --method gp");
        return false;
    }
    // Plagemann et al. III-IV: the column range function, trained exactly as `gp train` does.
    GpTrainOptions g;
    g.dataset = o.dataset;
    g.frames = o.frames;
    g.out = o.out;
    g.features = flags.features;
    g.gbp = flags.gbp;
    run_gp_train(g, quiet);
    return true;
}

void add_scan_method_options(CLI::App* cmd, ScanMethodFlags& flags) {
    cmd->add_option("--method", flags.method,
                    "model: the method of the --model file (PixelLaser kNN, or a GP range "
                    "function from 'train --method gp'); flood: the training-free flood-fill "
                    "floor (Taylor et al.), no model")
        ->capture_default_str()
        ->check(CLI::IsMember({"model", "flood"}));
}

bool is_gp_model_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char c = 0;
    while (in.get(c))
        if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return c == '{';
    return false;  // unreadable or empty: the PixelLaser reader names the problem
}

namespace {

// --columns N as a GP scan's beam step: N beams over the column image (a panorama's width, or
// the frame's); "all" is every column. Without --columns, gp scan's default step.
int gp_beam_step(const CLI::App& cmd, const ScanOptions& o) {
    if (!cmd.count("--columns")) return GpScanOptions{}.beam_step;
    const int n = parse_columns(o.columns);
    if (n == 0) return 1;
    const io::Dataset ds = io::read_dataset(o.dataset);
    const int width =
        ds.info.omni ? camera::OmniUnwarper(*ds.info.omni).size().width : ds.info.camera.width;
    return std::max(1, width / n);
}

}  // namespace

bool scan_by_other_method(const CLI::App& cmd, const ScanOptions& o, const ScanMethodFlags& flags,
                          bool quiet) {
    const bool flood = flags.method == "flood";
    if (flood && !o.model.empty())
        throw UsageError("--method flood needs no --model (it is training-free)");
    if (!flood && o.model.empty()) throw UsageError("--model is required (or --method flood)");
    const bool selfsup = !flood && io::is_selfsup_model_file(o.model);
    if (!flood && !selfsup && !is_gp_model_file(o.model)) return false;
    if (selfsup && (o.pictures || !o.rosbag_out.empty()))
        throw UsageError("--pictures, --rosbag: not available for selfsup models");
    if (!flood && o.pictures) throw UsageError("--pictures: not available for GP models");
    io::StagedFolder staged(o.out);  // as `scan`: every output moved into place together
    if (flood) {
        FloodOptions f;
        f.dataset = o.dataset;
        f.out = staged.path();
        f.frames = o.frames;
        if (cmd.count("--columns")) f.columns = o.columns == "all" ? "all" : o.columns;
        f.pictures = o.pictures;
        if (f.pictures) std::filesystem::create_directories(f.out / "pictures");
        run_flood(f, quiet);
    } else if (selfsup) {  // Maier et al.: I_p -> boundary -> scan (selfsup_jobs.cpp)
        const int beams = cmd.count("--columns") ? parse_columns(o.columns) : 0;
        run_selfsup_scan(o.model, o.dataset, o.frames, beams, staged.path(), quiet);
    } else {
        GpScanOptions g;
        g.model = o.model;
        g.dataset = o.dataset;
        g.out = staged.path();
        g.frames = o.frames;
        g.beam_step = gp_beam_step(cmd, o);
        run_gp_scan(g, quiet);
    }
    staged.commit("scans.jsonl");
    std::cout << "-> " << o.out.string() << "\n";
    return true;
}

}  // namespace monoscan::cli
