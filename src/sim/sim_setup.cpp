#include "sphereguard/sim/sim_setup.h"

#include "sphereguard/common/error.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/model/control_model_builder.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/sim/coarse_sphere_model.h"

namespace sg::sim {
namespace {

// The urdf, config and package directories the options leave out, from what the spheres
// file records.
void completeFromRecord(SimSetupOptions& options, std::vector<std::string>& warnings) {
  model::RobotSource source{options.urdf.string(), options.config.string(), {}, {}};
  for (const auto& [package, dir] : options.package_dirs) source.package_dirs.push_back(package + "=" + dir.string());
  model::completeFromRecord(options.spheres, source, warnings);
  if (source.urdf.empty())
    throw Error(ErrorKind::Usage, "--urdf", "",
                "needed: " + (options.spheres.empty()        ? std::string("no --spheres given")
                              : source.missing_urdf.empty() ? options.spheres.string() + " records no URDF"
                                                            : source.missing_urdf + " (moved? give --urdf)"));
  options.urdf = source.urdf;
  options.config = source.config;
  options.package_dirs = model::parsePackageDirs(source.package_dirs);
}

config::ControlDocument buildFromFitSpheres(const SimSetup& setup, const std::filesystem::path& spheres,
                                            std::vector<std::string>& warnings) {
  const fit::SphereSet set = model::readFitSpheres(spheres, warnings);
  model::BuildOptions build;
  build.warnings = &warnings;
  const robot::RobotConfig config =
      setup.robot_config ? *setup.robot_config : model::configForUnconfiguredFit(setup.robot, set);
  return model::buildControlModel(setup.robot, config, set, build);
}

}  // namespace

SimSetup loadSimSetup(SimSetupOptions options) {
  SimSetup setup;
  completeFromRecord(options, setup.warnings);
  if (!options.config.empty()) setup.robot_config = robot::loadRobotConfig(options.config);
  robot::LoadOptions load;
  load.package_dirs = options.package_dirs;
  setup.package_dirs = options.package_dirs;
  setup.robot = robot::RobotModel::load(options.urdf, load);
  if (options.coarse_spheres > 0) {
    if (!setup.robot_config)
      throw Error(ErrorKind::Usage, "--coarse-spheres", std::to_string(options.coarse_spheres),
                  "needs --config to name the arms");
    const robot::GeometryKind kind =
        options.geometry.empty() ? setup.robot_config->geometry : robot::parseGeometryKind(options.geometry);
    setup.model = coarseSphereModel(setup.robot, setup.robot_config->arms, kind, options.coarse_spheres,
                                    setup.robot_config->repulsion_threshold);
    setup.model.controller = setup.robot_config->controller;
  } else {
    if (options.spheres.empty()) throw Error(ErrorKind::Usage, "--spheres", "", "a control-point YAML is required");
    if (!model::isControlYaml(options.spheres))
      setup.model = buildFromFitSpheres(setup, options.spheres, setup.warnings);
    else
      setup.model = config::readControlDocument(options.spheres);
  }
  // A one-arm robot is simulated against its own body and links: its second arm is the
  // placeholder, which the runtime treats as absent and the scenarios leave at rest.
  config::padToTwoArms(setup.model);
  if (setup.model.arms.size() != 2)
    throw Error(ErrorKind::ControlYaml, options.spheres.string(), "arms",
                "the simulation takes one or two arms, the model has " + std::to_string(setup.model.arms.size()));
  setup.geometry = options.geometry.empty() ? robot::parseGeometryKind(setup.model.geometry)
                                            : robot::parseGeometryKind(options.geometry);
  if (setup.robot_config)
    setup.simulation = parseSimulationConfig(setup.robot_config->simulation_yaml, options.config.string());
  setup.truth = std::make_unique<MeshGroundTruth>(setup.robot, setup.model, setup.geometry);
  return setup;
}

}  // namespace sg::sim
