// `monoscan cluster`: unsupervised terrain clusters from RGB-D (+ infrared) frames (Zeltner 3.2):
// prepared input -> feature encoder -> a ClusterBuilder -> lookup table from geometry and the
// fan test -> per-frame traversability masks, cluster pictures, the cluster-id and occupancy
// grids, and with the simulator's materials metrics.json (docs/cluster.md).

#include <memory>

#include "cluster_jobs.hpp"
#include "cluster_run.hpp"
#include "commands.hpp"

namespace monoscan::cli {

void register_cluster(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "cluster",
        "unsupervised terrain clusters from RGB-D(+IR) frames (Zeltner; docs/cluster.md)");
    auto o = std::make_shared<ClusterRunOptions>();
    cmd->add_option("--dataset", o->dataset, "dataset folder with colour and depth")
        ->required()
        ->check(non_empty_path());
    cmd->add_option("--out", o->out, "output folder")->required()->check(non_empty_path());
    cmd->add_option("--model", o->model, "trained autoencoder folder (monoscan train)");
    cmd->add_option("--encoder", o->encoder, "feature encoder without a model: cells")
        ->capture_default_str();
    cmd->add_option("--builder", o->builder_name, "fixed, averaging, kmeans or simple")
        ->capture_default_str();
    cmd->add_option("--search", o->search_name, "fd, bd, bcs or bas (Table 3.1 says which)")
        ->capture_default_str();
    cmd->add_option("--frames", o->frames, "frame range A:B (Python slice)");
    cmd->add_flag("--reverse", o->reverse, "process the frames in reverse order");
    cmd->add_flag("--standardise", o->standardise,
                  "scale each feature dimension to mean 0 and spread 1 (fitted on 10 frames)");
    cmd->add_option("--k", o->cluster.init_k, "k-means clusters (init, kmeans builder)")
        ->capture_default_str()
        ->check(in_range(1, 1000));
    cmd->add_option("--distance-limit", o->cluster.distance_limit, "simple: radius limit")
        ->capture_default_str()
        ->check(greater_than(0.0));
    cmd->add_option("--similarity-limit", o->cluster.similarity_limit,
                    "simple/kmeans with bcs, bas: similarity lower bound")
        ->capture_default_str()
        ->check(bounds_check(0.0, true, 1.0));
    cmd->add_option("--min-hits", o->cluster.min_hits, "simple: rejection limit")
        ->capture_default_str()
        ->check(in_range(0, 1000000));
    cmd->add_option("--fan-reach-mm", o->lookup.fan_reach_mm,
                    "pixels farther than this do not count in the fan test")
        ->capture_default_str()
        ->check(in_range(1, 65535));
    cmd->add_option("--moving-share", o->lookup.moving_share,
                    "share of a candidate's tested pixels that must move for drivable")
        ->capture_default_str()
        ->check(bounds_check(0.0, true, 1.0));
    cmd->add_option("--fan-evidence", o->fan_evidence_name,
                    "the fan test decides per cluster, or per connected region voting for its "
                    "cluster (vote), or also for that frame's mask (frame)")
        ->capture_default_str();
    cmd->add_option("--region-min-tested", o->regions.min_tested,
                    "tested pixels a region needs for its own decision")
        ->capture_default_str()
        ->check(in_range(1, 1000000));
    cmd->add_option(
           "--region-still-reach-mm", o->regions.still_reach_mm,
           "a region that does not move is an obstacle only from its pixels nearer than this")
        ->capture_default_str()
        ->check(in_range(1, 65535));
    cmd->add_option("--region-tested-share", o->regions.min_tested_share,
                    "share of a region's off-ground pixels that must be tested for its decision")
        ->capture_default_str()
        ->check(bounds_check(0.0, false, 1.0));
    cmd->add_option("--fan-device", o->fan_device,
                    "serial device of the fan (default: the simulated fan)");
    cmd->add_option("--fan-reply", o->fan_reply, "read the fan's answers from this file");
    cmd->add_option("--figure-frames", o->figure_frames, "frames in figure.png")
        ->capture_default_str()
        ->check(in_range(0, 20));
    cmd->callback([o, &global] { run_cluster(*o, global.quiet); });
}

}  // namespace monoscan::cli
