// `sphereguard compare`: another tool's sphere set (cuRobo, a spherized URDF, or ours)
// evaluated with the same metrics code as our fits, side by side with ours, link by link.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/console.h"
#include "common/error.h"
#include "fit/robot_fitter.h"
#include "fit/sphere_set_io.h"
#include "model/robot_source.h"
#include "robot/robot_config.h"
#include "robot/robot_model.h"

namespace sg::cli {
namespace {

struct CompareOptions {
  std::string urdf, config, spheres, format, ours, geometry;
  uint64_t seed = 1;
  int threads = 0;
  std::vector<std::string> package_dirs;
};

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}
std::string cell(const std::string& s, size_t width) { return s.size() >= width ? s : std::string(width - s.size(), ' ') + s; }

std::string columns(const fit::Metrics* m) {
  if (m == nullptr) return cell("-", 4) + cell("-", 9) + cell("-", 9) + cell("-", 8) + cell("-", 9);
  return cell(std::to_string(m->n), 4) + cell(fixed(100 * m->surface_coverage, 1) + "%", 9) +
         cell(fixed(1000 * m->gap_max, 1), 9) + cell(fixed(m->excess_ratio, 3), 8) + cell(fixed(1000 * m->protrusion_max, 1), 9);
}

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

  std::vector<std::string> order;
  auto add = [&](const fit::SphereSet& set) {
    for (const auto& l : set.links)
      if (std::find(order.begin(), order.end(), l.link) == order.end()) order.push_back(l.link);
  };
  if (ours) add(*ours);
  add(theirs);
  size_t width = 8;
  for (const auto& l : order) width = std::max(width, l.size() + 2);
  const std::string head = cell("n", 4) + cell("coverage", 9) + cell("gap[mm]", 9) + cell("excess", 8) + cell("prot[mm]", 9);
  std::cout << "geometry: " << robot::geometryKindName(kind) << "; theirs: " << theirs.source << "\n";
  std::cout << std::string(width, ' ') << (ours ? "  | ours" + std::string(head.size() - 4, ' ') : "") << "  | theirs\n";
  std::cout << "link" << std::string(width - 4, ' ') << (ours ? "  |" + head : "") << "  |" << head << "\n";
  for (const auto& link : order) {
    std::cout << link << std::string(width - link.size(), ' ');
    if (ours) std::cout << "  |" << columns(ours->find(link) ? &ours->find(link)->metrics : nullptr);
    std::cout << "  |" << columns(theirs.find(link) ? &theirs.find(link)->metrics : nullptr) << "\n";
  }
  std::cout << "total" << std::string(width - 5, ' ');
  if (ours) std::cout << "  |" << columns(&ours->total);
  std::cout << "  |" << columns(&theirs.total) << "\n";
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
