#pragma once
// The `simulation:` section of a robot config (configs/*.yaml), kept there as YAML text by
// robot::RobotConfig::simulation_yaml. Every key is optional; absent ones get defaults
// derived from the arms (see scenario.h).
//
//   simulation:
//     duration: 20                 # [s] per run
//     orientation: free            # free | hold (home orientation; random: the sampled target's)
//     planner: {gain: 1.5, max_speed: 0.2, angular_gain: 1.5, max_angular_speed: 0.5, tolerance: 0.01}
//     home: {left: [0, -0.5, ...], right: [...]}   # joint positions per arm name
//     same_target: [0.5, 0, 0.3]   # root frame [m]
//     crossing:                    # explicit variants (replace the derived ones)
//       - {left: [x, y, z], right: [x, y, z]}
//     crossing_depth: 0.2          # [m] how far past the middle each crossing target lies (at most)
//     crossing_offset: 0.1         # [m] vertical offset of the high/low crossing variants
//     random: {conflict_distance: 0.1, spread: 0.5, clearance: 0.05}
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/sim/planner.h"

namespace sg::sim {

struct CrossingTargets {
  Eigen::Vector3d left = Eigen::Vector3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
};

struct RandomScenarioSettings {
  double conflict_distance = 0.10;  // [m] the two straight EE paths come at least this close
  double spread = 1.0;              // target joints sampled in home ± spread·(half the joint range)
  double clearance = 0.05;          // [m] sphere gap required at home and at the targets
};

struct SimulationConfig {
  double duration = 20.0;
  bool hold_orientation = false;
  PlannerParameters planner;
  std::map<std::string, std::vector<double>> home;  // arm name → joint positions
  std::optional<Eigen::Vector3d> same_target;
  std::vector<CrossingTargets> crossing;
  double crossing_depth = 0.2;
  double crossing_offset = 0.1;
  RandomScenarioSettings random;
};

// Parses the section's YAML text (the mapping under `simulation:`; "" gives the defaults).
// Unknown keys and bad values throw sg::Error(RobotConfig) "FILE: simulation.KEY: what".
SimulationConfig parseSimulationConfig(const std::string& yaml_text, const std::string& file_label);

}  // namespace sg::sim
