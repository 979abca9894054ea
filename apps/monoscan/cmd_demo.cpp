// `monoscan demo`: the end-to-end job: simulate, train, scan, evaluate

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_demo(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand("demo", "the end-to-end job: simulate, train, scan, evaluate");
    cmd->callback([] { throw monoscan::Error("'demo' is not implemented yet"); });
}

}  // namespace monoscan::cli
