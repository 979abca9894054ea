// monoscan's autoencoder module: the libtorch half of `train --method autoencoder` and of
// `cluster --model` behind the AutoencoderModuleApi table (autoencoder_module.hpp).

#include "autoencoder_module.hpp"
#include "autoencoder/autoencoder.hpp"
#include "autoencoder/model_folder.hpp"
#include "train_autoencoder.hpp"

extern "C" __attribute__((visibility("default"))) const monoscan::cli::AutoencoderModuleApi*
monoscan_autoencoder_module() {
    // The encoder's passes reuse freed memory instead of page-faulting it in anew per frame.
    static const bool kept = monoscan::autoencoder::keep_freed_memory();
    (void)kept;
    static const monoscan::cli::AutoencoderModuleApi api{
        monoscan::cli::AutoencoderModuleApi::kVersion, &monoscan::cli::run_train_autoencoder,
        [](const std::filesystem::path& dir) { return monoscan::autoencoder::load_encoder(dir); }};
    return &api;
}
