// `monoscan train`: train a traversability classifier from labelled frames

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_train(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd =
        app.add_subcommand("train", "train a traversability classifier from labelled frames");
    cmd->callback([] { throw monoscan::Error("'train' is not implemented yet"); });
}

}  // namespace monoscan::cli
