// `monoscan features`: accuracy of each feature alone and in pairs (PixelLaser study)

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_features(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand(
        "features", "accuracy of each feature alone and in pairs (PixelLaser study)");
    cmd->callback([] { throw monoscan::Error("'features' is not implemented yet"); });
}

}  // namespace monoscan::cli
