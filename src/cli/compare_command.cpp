// `sphereguard compare`: another tool's sphere set (cuRobo, a spherized URDF, or ours)
// evaluated with the same metrics code as our fits, side by side with ours, link by link.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/console.h"
#include "sphereguard/common/error.h"
#include "sphereguard/fit/metrics_table.h"
#include "sphereguard/fit/robot_fitter.h"
#include "sphereguard/fit/sphere_set_io.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::cli {
namespace {

struct CompareOptions {
  std::string urdf, config, spheres, format, ours, geometry;
  uint64_t seed = 1;
  int threads = 0;
  std::vector<std::string> package_dirs;
};

void runCompare(const CompareOptions& cmd) {
  std::optional<robot::RobotConfig> config;
  if (!cmd.config.empty()) config = robot::loadRobotConfig(cmd.config);
  robot::LoadOptions load;
  load.package_dirs = model::parsePackageDirs(cmd.package_dirs);
  const robot::RobotModel model = robot::RobotModel::load(cmd.urdf, load);
  robot::GeometryKind kind = config ? config->geometry : robot::GeometryKind::Collision;
  if (!cmd.geometry.empty()) kind = robot::parseGeometryKind(cmd.geometry);

  const fit::SphereSet theirs_raw = fit::readSphereSet(cmd.spheres, fit::parseSphereSetFormat(cmd.format));
  const fit::SphereSet theirs = fit::evaluateSphereSet(model, theirs_raw, kind, cmd.seed, {}, cmd.threads);
  std::optional<fit::SphereSet> ours;
  if (!cmd.ours.empty())
    ours = fit::evaluateSphereSet(model, fit::readOurSpheres(cmd.ours), kind, cmd.seed, {}, cmd.threads);

  std::cout << "geometry: " << robot::geometryKindName(kind) << "; theirs: " << theirs.source << "\n";
  std::cout << fit::comparisonTable(ours ? &*ours : nullptr, theirs);
  if (!theirs.note.empty()) std::cout << "theirs: " << theirs.note << "\n";
  if (ours && !ours->note.empty()) std::cout << "ours: " << ours->note << "\n";
}

}  // namespace

void registerCompareCommand(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  auto* cmd = app.add_subcommand("compare", "Evaluate another tool's sphere set with our metrics, next to ours");
  cmd->description(
      "Evaluate another tool's spheres on the robot's own geometry with the same metrics code as\n"
      "`fit` (coverage, worst gap, excess ratio, protrusion) and print them link by link, next to\n"
      "ours when --ours is given. Spheres on links fixed to a moving link count for that link.\n\n"
      "Example:\n"
      "  sphereguard compare --urdf panda/franka_panda.urdf --spheres panda/curobo_franka.yml \\\n"
      "      --format curobo --ours output/panda/spheres.yaml");
  cmd->add_option("--urdf", options->urdf, "The robot's URDF")->required()->check(CLI::ExistingFile);
  cmd->add_option("--config", options->config, "Robot config (for the geometry kind)")->check(CLI::ExistingFile);
  cmd->add_option("--spheres", options->spheres, "The other sphere set")->required()->check(CLI::ExistingFile);
  cmd->add_option("--format", options->format, "curobo | xrdf | urdf | ours")
      ->required()
      ->check(CLI::IsMember({"curobo", "xrdf", "urdf", "ours"}));
  cmd->add_option("--ours", options->ours, "Our spheres.yaml (from `fit`)")->check(CLI::ExistingFile);
  cmd->add_option("--geometry", options->geometry, "collision (default) or visual")
      ->check(CLI::IsMember({"collision", "visual"}));
  cmd->add_option("--seed", options->seed, "Seed of the evaluation samples");
  cmd->add_option("--threads", options->threads, "Worker threads (default: all cores)");
  cmd->add_option("--package-dir", options->package_dirs, "Where a ROS package lives: PKG=DIR (repeatable)");
  cmd->callback([options] { runCompare(*options); });
}

}  // namespace sg::cli
