// `sphereguard import`: another tool's sphere set (cuRobo collision_spheres, a spherized
// URDF) as our control-point YAML, so it can be compared, simulated and run as ours.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/console.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/model/robot_source.h"

namespace sg::cli {
namespace {

struct ImportOptions {
  std::string format;
  std::string file;
  std::string out;
  model::RobotSource robot;
  int pair_samples = 1000;
  unsigned seed = 1;
};

void runImport(const ImportOptions& options) {
  std::vector<std::string> warnings;
  model::BuildOptions build;
  build.pair_samples = options.pair_samples;
  build.pair_seed = options.seed;
  build.warnings = &warnings;
  const fit::SphereSet set = model::readForeignSpheres(options.format, options.file, build, warnings);
  const model::LoadedRobot robot = model::loadRobotSource(options.robot);
  const config::ControlDocument model = model::buildControlModel(robot.model, robot.config, set, build);
  config::writeControlYaml(options.out, model);
  size_t spheres = 0;
  for (const auto& link : set.links) spheres += link.spheres.size();
  std::cout << "imported " << spheres << " spheres on " << set.links.size() << " links from " << options.file << " into "
            << options.out << "\n";
  printModelSummary(std::cout, model);
  printWarnings(warnings);
}

}  // namespace

void registerImportCommand(CLI::App& app) {
  auto options = std::make_shared<ImportOptions>();
  auto* cmd = app.add_subcommand("import", "Turn a cuRobo sphere set, an XRDF or a spherized URDF into a control-point YAML");
  cmd->description(
      "Read another tool's spheres and write them as our control-point YAML (the same model\n"
      "`fit` + `export` give: arm chains, spheres on frames, ignored pairs, source hash).\n"
      "  curobo  a cuRobo robot config (robot_cfg.kinematics.collision_spheres, inline or naming\n"
      "          a spheres file) or a bare spheres file (top-level collision_spheres); its\n"
      "          self_collision_ignore is merged after checking every link name against the URDF\n"
      "  xrdf    an XRDF (cuRobo / Isaac Sim): the geometry group its collision section names,\n"
      "          and self_collision.ignore, merged as for curobo\n"
      "  urdf    a URDF whose links carry <sphere> collision elements\n"
      "In all, spheres with radius <= 0 (cuRobo's placeholders) are skipped and counted in a\n"
      "warning, as compare and report do.\n"
      "The arms come from --config, or are proposed from the URDF when it is absent.\n\n"
      "Example:\n"
      "  sphereguard import --format curobo --urdf panda/franka_panda.urdf panda/curobo_franka.yml \\\n"
      "      --out out/panda-curobo/spheres.yaml");
  cmd->add_option("--format", options->format, "curobo | xrdf | urdf")->required()->check(CLI::IsMember({"curobo", "xrdf", "urdf"}));
  cmd->add_option("file", options->file, "The sphere set to import")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", options->out, "Control-point YAML to write (atomically)")->required();
  cmd->add_option("--urdf", options->robot.urdf, "The robot's URDF (default: the config's urdf)");
  cmd->add_option("--config", options->robot.config, "Robot config naming the arms, margins and controller parameters")
      ->check(CLI::ExistingFile);
  cmd->add_option("--package-dir", options->robot.package_dirs, "PKG=DIR for package:// mesh paths (repeatable)");
  cmd->add_option("--pair-samples", options->pair_samples, "Random poses for the ignored-pair search")->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the ignored-pair search")->capture_default_str();
  cmd->callback([options] { runImport(*options); });
}

}  // namespace sg::cli
