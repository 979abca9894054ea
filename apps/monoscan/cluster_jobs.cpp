// `monoscan cluster`'s work: the feature encoder chosen, the frames clustered, the lookup
// decided and every output written (cmd_cluster.cpp registers the options).

#include "cluster_jobs.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "autoencoder_module.hpp"
#include "cluster/cell_stats_encoder.hpp"
#include "cluster/cluster_builder.hpp"
#include "cluster/feature_scaling.hpp"
#include "cluster_outputs.hpp"
#include "cluster_run.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/progress.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;

namespace {

/// The one place the feature encoder is chosen: the autoencoder a `train --method autoencoder`
/// made (--model), or the cells stand-in.
std::unique_ptr<cluster::FeatureEncoder> make_encoder(const ClusterRunOptions& o, int channels) {
    if (!o.model.empty()) {
        const AutoencoderModuleApi* module = autoencoder_module();
        if (!module) throw Error(o.model.string(), 0, "this build has no autoencoder (libtorch)");
        std::unique_ptr<cluster::FeatureEncoder> network = module->load_encoder(o.model);
        if (network->channels() != channels)
            throw Error(o.model.string(), 0,
                        "the network takes " + std::to_string(network->channels()) +
                            " channels, the dataset's frames give " + std::to_string(channels) +
                            (channels == 5 ? " (colour, depth, infrared)" : " (colour, depth)"));
        return network;
    }
    if (o.encoder == "cells") return std::make_unique<cluster::CellStatsEncoder>(channels, 8);
    throw UsageError("--encoder must be cells (or give --model for the autoencoder)");
}

}  // namespace

void run_cluster(ClusterRunOptions o, bool quiet) {
    const auto builder = cluster::builder_from_name(o.builder_name);
    const auto search = cluster::search_from_name(o.search_name);
    if (!builder) throw UsageError("--builder must be fixed, averaging, kmeans or simple");
    if (!search) throw UsageError("--search must be fd, bd, bcs or bas");
    const auto fan_evidence = cluster::fan_evidence_from_name(o.fan_evidence_name);
    if (!fan_evidence) throw UsageError("--fan-evidence must be cluster, vote or frame");
    o.fan_evidence = *fan_evidence;
    o.cluster.builder = *builder;
    o.cluster.search = *search;
    try {
        o.cluster.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const io::Dataset dataset = io::read_dataset(o.dataset);
    ClusterRun run(dataset, o);  // checks every frame's files before any work
    std::unique_ptr<cluster::FeatureEncoder> encoder = make_encoder(o, run.channels());
    if (o.standardise) {
        // Fitted once on up to 10 frames spread over the run, then fixed for every frame.
        std::vector<cluster::FeatureMap> sample;
        const std::size_t n = run.order().size(), picks = std::min<std::size_t>(10, n);
        for (std::size_t k = 0; k < picks; ++k)
            sample.push_back(run.encode_frame(run.order()[k * n / picks], *encoder));
        cluster::FeatureScaling scaling = cluster::FeatureScaling::fit(sample);
        encoder =
            std::make_unique<cluster::StandardisedEncoder>(std::move(encoder), std::move(scaling));
    }
    auto clusters = cluster::make_cluster_builder(o.cluster);

    io::Progress progress("cluster", run.order().size(), quiet);
    for (const int i : run.order()) {
        run.add_frame(i, *encoder, *clusters);
        progress.tick();
    }
    progress.finish();
    const cluster::ClusterLookup lookup = run.decide();

    fs::create_directories(o.out);
    ClusterMapper mapper(0.05);
    run.write_frames(o.out, lookup, mapper);
    io::write_file_atomic(o.out / "lookup.csv", run.lookup_csv(lookup));
    if (!mapper.empty()) {
        const mapping::Grid<int> ids = mapper.id_grid();
        mapping::MappingConfig map_config;
        io::write_occupancy_map(o.out / "occupancy", mapper.occupancy(ids, lookup), map_config);
        io::write_image_atomic(o.out / "cluster_grid.png", id_grid_picture(ids));
    }
    nlohmann::json metrics = run.metrics(lookup, *clusters);
    metrics["stability"] = run.stability(*encoder, *clusters);  // after: it labels again
    metrics["encoder"] = o.model.empty() ? o.encoder : "autoencoder";
    metrics["standardised"] = o.standardise;
    io::write_file_atomic(o.out / "metrics.json", metrics.dump(2) + "\n");
    std::cout << "clustered " << run.order().size() << " frames with "
              << cluster::builder_name(o.cluster.builder) << "/"
              << cluster::search_name(o.cluster.search) << ": " << metrics["clusters"]
              << " clusters";
    if (metrics.contains("purity"))
        std::cout << ", purity " << metrics["purity"] << ", nmi " << metrics["nmi"];
    if (metrics.contains("grass_drivable"))
        std::cout << ", grass drivable " << metrics["grass_drivable"] << ", rigid obstacle "
                  << metrics["rigid_obstacle"];
    std::cout << " -> " << o.out.string() << "\n";
}

}  // namespace monoscan::cli
