// `monoscan eval`: compare range scans with a dataset's ground truth

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_eval(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("eval", "compare range scans with a dataset's ground truth");
    cmd->callback([] { throw monoscan::Error("'eval' is not implemented yet"); });
}

}  // namespace monoscan::cli
