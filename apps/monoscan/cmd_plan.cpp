// `monoscan plan`: plan a path in a map (A* on an inflated costmap)

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_plan(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("plan", "plan a path in a map (A* on an inflated costmap)");
    cmd->callback([] { throw monoscan::Error("'plan' is not implemented yet"); });
}

}  // namespace monoscan::cli
