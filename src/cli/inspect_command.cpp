// `sphereguard inspect URDF`: what sphereguard sees in a robot before fitting anything —
// the kinematic tree, the arms, each link's geometry and what could not be loaded.
#include <CLI/CLI.hpp>

#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/console.h"
#include "sphereguard/common/error.h"
#include "sphereguard/fit/robot_fitter.h"
#include "sphereguard/geometry/mesh_shape.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_inspection.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::cli {

namespace {

struct InspectOptions {
  std::string urdf;
  std::string config;
  std::vector<std::string> package_dirs;
  std::string geometry;  // "" = the config's choice, else collision
};

void runInspect(const InspectOptions& options) {
  std::optional<robot::RobotConfig> config;
  if (!options.config.empty()) config = robot::loadRobotConfig(options.config);

  robot::LoadOptions load;
  load.package_dirs = model::parsePackageDirs(options.package_dirs);
  const robot::RobotModel model = robot::RobotModel::load(options.urdf, load);

  robot::GeometryKind geometry = config ? config->geometry : robot::GeometryKind::Collision;
  if (!options.geometry.empty()) geometry = robot::parseGeometryKind(options.geometry);

  robot::RobotInspection inspection = robot::inspectRobot(model, geometry, config ? &*config : nullptr);
  // What fit will make of each open surface: its holes filled, or its convex hull (and why).
  for (auto& link : inspection.links) {
    if (link.triangles == 0 || link.topology.closed()) continue;
    try {
      const geometry::MeshShape shape = fit::linkShape(model, link.link, geometry);
      link.solid_note = shape.repair().filled_holes > 0
                            ? "closed by filling " + std::to_string(shape.repair().filled_holes) + " hole(s)"
                            : std::string(shape.solidKind()) + " (" + shape.repair().note + ")";
    } catch (const Error& e) {
      link.solid_note = std::string("unusable: ") + e.what();
    }
  }
  std::cout << robot::formatInspection(model, inspection);
  if (!inspection.errors.empty())
    std::cout << "\nwarning: " << inspection.errors.size() << " geometry element(s) could not be loaded (listed above); "
              << "the rest of the robot loaded.\n";
}

}  // namespace

void registerInspectCommand(CLI::App& app) {
  auto options = std::make_shared<InspectOptions>();
  auto* cmd = app.add_subcommand("inspect", "Show what sphereguard reads from a URDF: tree, arms, link geometry");
  cmd->description(
      "Show what sphereguard reads from a URDF before you fit anything:\n"
      "  - the kinematic tree (every joint with its type and limits),\n"
      "  - the arms: from --config, or proposed automatically (chains of >= 6 movable joints),\n"
      "  - per link: the geometry's source files, triangle count, whether it is a closed surface,\n"
      "    its volume (closed meshes only) and bounding box in the link frame, and for an open\n"
      "    surface what fit makes of it (its holes filled, or its convex hull and why),\n"
      "  - the geometry elements that could not be loaded (missing or broken mesh files).\n"
      "Missing meshes are reported but do not fail the command (exit 0 with a warning count);\n"
      "a broken URDF (malformed XML, two roots, joint loops) fails with exit code 3.\n\n"
      "Example:\n"
      "  sphereguard inspect baxter_description/urdf/baxter.urdf --config configs/baxter.yaml");
  cmd->add_option("urdf", options->urdf, "The robot's URDF file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--config", options->config,
                  "Robot config (configs/*.yaml) naming the arms and the geometry to use; without it arms are proposed")
      ->check(CLI::ExistingFile);
  cmd->add_option("--package-dir", options->package_dirs,
                  "Where a ROS package lives, for package://PKG/... mesh paths: PKG=DIR (repeatable). Without it "
                  "sphereguard looks for a folder named PKG above the URDF, then in ROS_PACKAGE_PATH");
  cmd->add_option("--geometry", options->geometry,
                  "Which link geometry to report: collision (default, or the config's choice) or visual")
      ->check(CLI::IsMember({"collision", "visual"}));
  cmd->callback([options] { runInspect(*options); });
}

}  // namespace sg::cli
