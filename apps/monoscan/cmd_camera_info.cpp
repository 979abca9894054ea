// `monoscan camera-info`: range versus image row for a mounted camera

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_camera_info(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("camera-info", "range versus image row for a mounted camera");
    cmd->callback([] { throw monoscan::Error("'camera-info' is not implemented yet"); });
}

}  // namespace monoscan::cli
