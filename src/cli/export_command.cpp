// Placeholder until the 'export' subcommand lands: it says so and fails.
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "common/error.h"

namespace sg::cli {

void registerExportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "(not built yet)");
  cmd->callback([] { throw Error(ErrorKind::Internal, "'export' is not built yet"); });
}

}  // namespace sg::cli
