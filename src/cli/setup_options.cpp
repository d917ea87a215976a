#include "sphereguard/cli/setup_options.h"

#include <CLI/CLI.hpp>

#include "sphereguard/cli/console.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/sim/sim_setup.h"

namespace sg::cli {

void addSetupOptions(CLI::App* cmd, sim::SimSetupOptions& setup, const char* config_use, bool spheres_required) {
  auto* spheres = cmd->add_option("--spheres", setup.spheres, "Control-point YAML (sphereguard export) or fit's spheres.yaml")
                      ->check(CLI::ExistingFile);
  if (spheres_required) spheres->required();
  cmd->add_option("--urdf", setup.urdf,
                  "The robot's URDF, its meshes the ground truth (default: the one the spheres file records)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--config", setup.config,
                  std::string("Robot config (configs/*.yaml): ") + config_use + " (default: the one the spheres file records)")
      ->check(CLI::ExistingFile);
  // Parsed into setup.package_dirs after the command line is read.
  auto entries = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--package-dir", *entries, "Where a ROS package lives: PKG=DIR (repeatable; default: as recorded)");
  cmd->parse_complete_callback([entries, &setup] { setup.package_dirs = model::parsePackageDirs(*entries); });
}

sim::SimSetup loadSetup(const sim::SimSetupOptions& options) {
  sim::SimSetup setup = sim::loadSimSetup(options);
  printWarnings(setup.warnings);
  return setup;
}

}  // namespace sg::cli
