// `monoscan sim`: render a ground-truth dataset from a simulated world

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_sim(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("sim", "render a ground-truth dataset from a simulated world");
    cmd->callback([] { throw monoscan::Error("'sim' is not implemented yet"); });
}

}  // namespace monoscan::cli
