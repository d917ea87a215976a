// Placeholder until the 'fit' subcommand lands: it says so and fails.
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "common/error.h"

namespace sg::cli {

void registerFitCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("fit", "(not built yet)");
  cmd->callback([] { throw Error(ErrorKind::Internal, "'fit' is not built yet"); });
}

}  // namespace sg::cli
