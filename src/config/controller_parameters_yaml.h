#pragma once
// The `controller:` map, read into ControllerParameters. The control-point YAML and the
// robot configs (configs/*.yaml) both have one; they share this reader so that they share
// one vocabulary, one set of checks and one set of defaults (those of ControllerParameters).
// Internal to sphereguard (yaml-cpp types appear here, through strict_yaml.h); the runtime
// reads controller parameters through readControlYaml (control_yaml.h).
//
// Keys, every one optional (docs/control_points.md): rate_hz, v_max, alpha, rho (> 0);
// damping (>= 0); mode (paper | guarded); beta_guard in (0, 1]; guard_clearance (>= 0);
// nullspace (its older name null_space_repulsion is still read; giving both is an error),
// all_active_pairs, intra_arm_pairs, body_pairs (absent = unset: by mode), yielding (bools);
// yield_rule (priority | nearer_target | frees_sooner); yield_arm (one of the arms);
// yield_after, yield_speed (> 0).
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/config/strict_yaml.h"

namespace sg::config {

// What the map is checked against, which differs between the two files.
struct ControllerYamlContext {
  // The names `yield_arm` may take: the arms of the model or of the robot config.
  std::vector<std::string> arm_names;
  // Whether `rho` is a key of the map. A robot config gives ρ once, at the top level
  // (`repulsion_threshold`, which also sets its default margins), so it has no `rho` here.
  bool rho_key = true;
};

// Reads the map `node` found at `path` ("controller") over the defaults of
// ControllerParameters. Failures go through `source`: sg::Error(ControlYaml)
// "FILE: line N: controller.KEY: what" for a control-point YAML, sg::Error(RobotConfig)
// "FILE: controller.KEY: what" for a robot config (strict::Source::kind and with_lines).
ControllerParameters readControllerParameters(const strict::Source& source, const YAML::Node& node,
                                              const std::string& path, const ControllerYamlContext& context);

}  // namespace sg::config
