// Placeholder until the 'import' subcommand lands: it says so and fails.
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "common/error.h"

namespace sg::cli {

void registerImportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("import", "(not built yet)");
  cmd->callback([] { throw Error(ErrorKind::Internal, "'import' is not built yet"); });
}

}  // namespace sg::cli
