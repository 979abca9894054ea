// `monoscan fit-range`: fit the row-to-range curve D = m/(row - horizon) + b

#include "commands.hpp"
#include "core/error.hpp"

namespace monoscan::cli {

void register_fit_range(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd =
        app.add_subcommand("fit-range", "fit the row-to-range curve D = m/(row - horizon) + b");
    cmd->callback([] { throw monoscan::Error("'fit-range' is not implemented yet"); });
}

}  // namespace monoscan::cli
