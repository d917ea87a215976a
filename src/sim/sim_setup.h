#pragma once
// Everything `sim`, `validate` and `audit` load before they run: the control-point model,
// the robot's meshes for the ground truth, and the config's `simulation:` section.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/config/control_document.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"
#include "sphereguard/sim/mesh_ground_truth.h"
#include "sphereguard/sim/simulation_config.h"

namespace sg::sim {

struct SimSetupOptions {
  std::filesystem::path spheres;   // control-point YAML; empty with coarse_spheres > 0
  std::filesystem::path urdf;      // required: the meshes of the ground truth
  std::filesystem::path config;    // optional robot config (simulation section, arms for coarse)
  std::string geometry;            // "" = the control model's (collision | visual)
  int coarse_spheres = 0;          // > 0: build a coarse mesh-slice model instead of reading --spheres
  std::map<std::string, std::filesystem::path> package_dirs;
};

struct SimSetup {
  std::map<std::string, std::filesystem::path> package_dirs;  // the ones the robot was loaded with
  robot::RobotModel robot;
  config::ControlDocument model;
  std::optional<robot::RobotConfig> robot_config;
  SimulationConfig simulation;
  robot::GeometryKind geometry = robot::GeometryKind::Collision;
  std::unique_ptr<MeshGroundTruth> truth;
  // What loading found worth saying (a recorded file changed since the fit, the model
  // builder's warnings): the caller says them.
  std::vector<std::string> warnings;
};

// `spheres` is a control-point YAML or fit's spheres.yaml; from the latter the control model
// is built (model::buildControlModel, with the config's arms, else the arms the spheres.yaml
// records, else arms proposed from the URDF). The urdf, config and package directories left
// empty are taken from what the spheres file records (model::completeFromRecord).
// Throws the loaders' sg::Errors (Io, ControlYaml, Urdf, RobotConfig, Usage); Usage when no
// URDF is given or recorded.
SimSetup loadSimSetup(SimSetupOptions options);

}  // namespace sg::sim
