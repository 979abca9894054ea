// `monoscan map`: build an occupancy grid from scans and poses

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_map(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("map", "build an occupancy grid from scans and poses");
    cmd->callback([] { throw monoscan::Error("'map' is not implemented yet"); });
}

}  // namespace monoscan::cli
