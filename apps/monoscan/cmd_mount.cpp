// `monoscan mount`: estimate the camera's height, pitch and roll from the floor

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_mount(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd =
        app.add_subcommand("mount", "estimate the camera's height, pitch and roll from the floor");
    cmd->callback([] { throw monoscan::Error("'mount' is not implemented yet"); });
}

}  // namespace monoscan::cli
