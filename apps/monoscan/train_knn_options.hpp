#pragma once
// `train`'s column-search options of the PixelLaser kNN method (thin legs, beam sides and
// edges, growing floor references, floor rows), registered apart from cmd_train.cpp.

#include <CLI/CLI.hpp>

#include "jobs.hpp"

namespace monoscan::cli {

void add_train_search_options(CLI::App* cmd, TrainOptions& o);

}  // namespace monoscan::cli
