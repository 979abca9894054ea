#pragma once
// The autoencoder's model folder (docs/autoencoder.md): `model.yaml` records the method, the
// input channels, the architecture and the training, and names the torch weights file beside
// it. This file pair is the module's only file I/O; writing them atomically is the caller's
// (the CLI's io::AtomicFileSet), reading them is here so that `cluster` needs one call.

#include <filesystem>
#include <memory>
#include <string>

#include "autoencoder/autoencoder.hpp"
#include "cluster/feature_encoder.hpp"

namespace monoscan::autoencoder {

inline constexpr const char* kModelFileName = "model.yaml";
inline constexpr const char* kWeightsFileName = "autoencoder.pt";

/// What model.yaml holds.
struct ModelInfo {
    Architecture architecture;
    TrainingConfig training;
    int max_depth_mm = 4000;  ///< the input preparation's depth range (cluster::NetworkInputConfig)
    std::string dataset;      ///< the dataset folder's name (no path of the machine)
    std::string frames;       ///< the frame range trained on, "A:B"
    int train_frames = 0, test_frames = 0;
    int epochs_run = 0, best_epoch = 0;
    double best_test_loss = 0.0;
    double seconds = 0.0;  ///< training wall time
};

/// model.yaml's text.
[[nodiscard]] std::string model_yaml(const ModelInfo& info);
/// Reads model.yaml; throws monoscan::Error naming the file (and line) on a missing file, a
/// method other than autoencoder or a bad architecture.
[[nodiscard]] ModelInfo read_model_yaml(const std::filesystem::path& file);

/// Writes the network's tensors as a torch archive to `file` (throws monoscan::Error naming it).
void save_weights(const ConvAutoencoder& network, const std::filesystem::path& file);
/// The network of a model folder (or of its model.yaml): the architecture from model.yaml, the
/// weights from the file it names. Throws monoscan::Error naming the file that is missing, is
/// not a torch archive or holds tensors of other shapes.
[[nodiscard]] ConvAutoencoder load_network(const std::filesystem::path& model_dir);
/// load_network as the ClusterBuilders' feature seam.
[[nodiscard]] std::unique_ptr<cluster::FeatureEncoder> load_encoder(
    const std::filesystem::path& model_dir);

}  // namespace monoscan::autoencoder
