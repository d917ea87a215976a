#include <CLI/CLI.hpp>

#include <iostream>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/exit_codes.h"
#include "sphereguard/cli/provenance.h"
#include "sphereguard/common/error.h"

namespace sg::cli {
int& commandExitStatus() {
  static int status = 0;
  return status;
}
}  // namespace sg::cli

int main(int argc, char** argv) {
  CLI::App app{
      "sphereguard: sphere collision models of robots and dual-arm self-collision avoidance.\n"
      "Fit spheres to a URDF's link meshes, export the control-point YAML, validate it in\n"
      "simulation against the real meshes, and link the runtime controller into your loop."};
  app.require_subcommand(1);
  sg::cli::recordCommandLine(argc, argv);
  app.footer("\nRun 'sphereguard COMMAND --help' for the options of one command.\n\n" + sg::cli::exitCodeTable());

  sg::cli::registerInspectCommand(app);
  sg::cli::registerMakeDemoRobotCommand(app);
  sg::cli::registerInitCommand(app);
  sg::cli::registerFitCommand(app);
  sg::cli::registerCompareCommand(app);
  sg::cli::registerExportCommand(app);
  sg::cli::registerImportCommand(app);
  sg::cli::registerSimCommand(app);
  sg::cli::registerValidateCommand(app);
  sg::cli::registerReportCommand(app);
  sg::cli::registerTuneCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : sg::cli::exitCodeOf(sg::ErrorKind::Usage);
  } catch (const sg::Error& e) {
    std::cout.flush();
    std::cerr << "sphereguard: error: " << e.what() << "\n";
    return sg::cli::exitCodeOf(e.kind());
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << "sphereguard: error: " << e.what() << "\n";
    return 1;
  }
  return sg::cli::commandExitStatus();
}
