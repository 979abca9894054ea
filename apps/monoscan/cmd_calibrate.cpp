// `monoscan calibrate`: calibrate camera intrinsics from chessboard images

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_calibrate(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd =
        app.add_subcommand("calibrate", "calibrate camera intrinsics from chessboard images");
    cmd->callback([] { throw monoscan::Error("'calibrate' is not implemented yet"); });
}

}  // namespace monoscan::cli
