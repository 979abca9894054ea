// `monoscan drive`: drive the simulated robot on camera scans alone

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_drive(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("drive", "drive the simulated robot on camera scans alone");
    cmd->callback([] { throw monoscan::Error("'drive' is not implemented yet"); });
}

}  // namespace monoscan::cli
