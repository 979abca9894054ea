// `monoscan localize`: Monte Carlo localization in a map

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_localize(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("localize", "Monte Carlo localization in a map");
    cmd->callback([] { throw monoscan::Error("'localize' is not implemented yet"); });
}

}  // namespace monoscan::cli
