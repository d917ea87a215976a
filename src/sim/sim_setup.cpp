#include "sim/sim_setup.h"

#include "common/error.h"
#include "config/control_yaml.h"
#include "sim/coarse_sphere_model.h"

namespace sg::sim {

SimSetup loadSimSetup(const SimSetupOptions& options) {
  SimSetup setup;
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
    if (options.build_model && options.is_control_yaml && !options.is_control_yaml(options.spheres))
      setup.model = options.build_model(setup.robot, setup.robot_config ? &*setup.robot_config : nullptr, options.spheres);
    else
      setup.model = config::readControlYaml(options.spheres);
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
