// `monoscan import`: bring RGB-D frames or plain images into a dataset folder

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_import(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd =
        app.add_subcommand("import", "bring RGB-D frames or plain images into a dataset folder");
    cmd->callback([] { throw monoscan::Error("'import' is not implemented yet"); });
}

}  // namespace monoscan::cli
