// Placeholder until the 'compare' subcommand lands: it says so and fails.
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "common/error.h"

namespace sg::cli {

void registerCompareCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("compare", "(not built yet)");
  cmd->callback([] { throw Error(ErrorKind::Internal, "'compare' is not built yet"); });
}

}  // namespace sg::cli
