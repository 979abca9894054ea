#pragma once
// libtorch in a module loaded on first use (`train --method autoencoder`, `cluster --model`),
// not linked into the binary: loading libtorch maps about 160 MB and runs its operator
// registrations, 0.9 s before the main() of every command, `--help` included
// (docs/design-notes.md). The module, monoscan_autoencoder.so beside the binary, is built only
// with MONOSCAN_WITH_TORCH; without it the two commands say this build has no autoencoder.

#include <filesystem>
#include <memory>
#include <string>

#include "cluster/feature_encoder.hpp"
#include "jobs.hpp"

namespace monoscan::cli {

struct AutoencoderTrainOptions;

struct AutoencoderModuleApi {
    static constexpr int kVersion = 1;
    int version = kVersion;
    /// run_train_autoencoder with libtorch (train_autoencoder.hpp).
    std::string (*train)(const TrainOptions&, const AutoencoderTrainOptions&, bool quiet) = nullptr;
    /// autoencoder::load_encoder: a trained network as the ClusterBuilders' feature encoder.
    std::unique_ptr<cluster::FeatureEncoder> (*load_encoder)(const std::filesystem::path&) =
        nullptr;
};
inline constexpr const char* kAutoencoderModuleSymbol = "monoscan_autoencoder_module";

/// The module's table, loaded once; nullptr when the module is not beside the binary (a build
/// without libtorch). Throws monoscan::Error naming the module when it is there but cannot be
/// loaded.
const AutoencoderModuleApi* autoencoder_module();

}  // namespace monoscan::cli
