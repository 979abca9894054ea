#pragma once
// `monoscan train --method autoencoder`: the thesis's convolutional autoencoder (Zeltner 3.2.2,
// docs/autoencoder.md), trained unsupervised on a dataset's colour and depth frames into a
// model folder. The options are always there; the training needs MONOSCAN_WITH_TORCH.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "jobs.hpp"

namespace monoscan::cli {

struct AutoencoderTrainOptions {
    std::string architecture = "default";  ///< default (8, 16, 32, 64 filters) or thesis
    std::vector<int> filters;              ///< one count per stack; overrides the architecture's
    std::vector<int> convs;                ///< convolutions per stack; overrides the architecture's
    bool no_pool_last = false;             ///< drop the last stack's pooling (Architecture)
    int epochs = 40;
    int patience = 5;
    double test_fraction = 0.22;
    int crop_px = 96;
    int crops_per_frame = 4;
    int batch_size = 4;
    double dropout = 0.5;
    double depth_weight = 10.0;
    double learning_rate = 1.0;
    double adadelta_eps = 1e-6;
    bool per_value_loss = false;  ///< TrainingConfig::per_image_loss = false
    bool no_mean_init = false;    ///< TrainingConfig::output_bias_at_mean = false
};

/// Adds the autoencoder's options to `train` as their own group.
void add_autoencoder_train_options(CLI::App* train, AutoencoderTrainOptions& options);
/// Trains and writes <out>/model.yaml, autoencoder.pt, training.csv, held_out_errors.csv and
/// first_steps.csv;
/// returns the line to print. Throws UsageError without libtorch or on bad settings.
std::string run_train_autoencoder(const TrainOptions& common,
                                  const AutoencoderTrainOptions& options, bool quiet);

}  // namespace monoscan::cli
