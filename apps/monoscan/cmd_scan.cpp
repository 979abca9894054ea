// `monoscan scan`: turn a dataset's images into range scans

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_scan(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("scan", "turn a dataset's images into range scans");
    cmd->callback([] { throw monoscan::Error("'scan' is not implemented yet"); });
}

}  // namespace monoscan::cli
