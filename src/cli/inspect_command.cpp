// Placeholder until the 'inspect' subcommand lands: it says so and fails.
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "common/error.h"

namespace sg::cli {

void registerInspectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("inspect", "(not built yet)");
  cmd->callback([] { throw Error(ErrorKind::Internal, "'inspect' is not built yet"); });
}

}  // namespace sg::cli
