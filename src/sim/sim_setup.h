#pragma once
// Everything `sim`, `validate` and `audit` load before they run: the control-point model,
// the robot's meshes for the ground truth, and the config's `simulation:` section.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "config/control_model.h"
#include "robot/robot_config.h"
#include "robot/robot_model.h"
#include "sim/mesh_ground_truth.h"
#include "sim/simulation_config.h"

namespace sg::sim {

struct SimSetupOptions {
  std::filesystem::path spheres;   // control-point YAML; empty with coarse_spheres > 0
  std::filesystem::path urdf;      // required: the meshes of the ground truth
  std::filesystem::path config;    // optional robot config (simulation section, arms for coarse)
  std::string geometry;            // "" = the control model's (collision | visual)
  int coarse_spheres = 0;          // > 0: build a coarse mesh-slice model instead of reading --spheres
  std::map<std::string, std::filesystem::path> package_dirs;
  // When set and `spheres` is not a control-point YAML (fit's spheres.yaml), builds the
  // control model from it (the CLI passes its builder: sim sits below it and cannot).
  std::function<bool(const std::filesystem::path&)> is_control_yaml;
  std::function<config::ControlModel(const robot::RobotModel&, const robot::RobotConfig*, const std::filesystem::path&)>
      build_model;
};

struct SimSetup {
  std::map<std::string, std::filesystem::path> package_dirs;  // the ones the robot was loaded with
  robot::RobotModel robot;
  config::ControlModel model;
  std::optional<robot::RobotConfig> robot_config;
  SimulationConfig simulation;
  robot::GeometryKind geometry = robot::GeometryKind::Collision;
  std::unique_ptr<MeshGroundTruth> truth;
};

// Throws the loaders' sg::Errors (Io, ControlYaml, Urdf, RobotConfig, Usage).
SimSetup loadSimSetup(const SimSetupOptions& options);

}  // namespace sg::sim
