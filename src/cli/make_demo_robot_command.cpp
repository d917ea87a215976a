// Placeholder until the 'make-demo-robot' subcommand lands: it says so and fails.
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "common/error.h"

namespace sg::cli {

void registerMakeDemoRobotCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("make-demo-robot", "(not built yet)");
  cmd->callback([] { throw Error(ErrorKind::Internal, "'make-demo-robot' is not built yet"); });
}

}  // namespace sg::cli
