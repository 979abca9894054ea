#pragma once
// `monoscan cluster`'s work (Zeltner 3.2): prepared input -> feature encoder -> a
// ClusterBuilder -> lookup table from geometry and the fan test -> masks, pictures, grids and
// metrics.json in the output folder.

#include "cluster_run.hpp"

namespace monoscan::cli {

/// Validates the options, clusters the dataset's frames and writes every output to `o.out`.
/// Throws UsageError for a bad option, monoscan::Error for bad input files.
void run_cluster(ClusterRunOptions o, bool quiet);

}  // namespace monoscan::cli
