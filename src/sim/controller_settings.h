#pragma once
// A robot config's controller section (and repulsion threshold) as the control model's
// controller parameters: used by `export` when it builds the control-point YAML and by the
// simulation when it builds a coarse model straight from the meshes.
#include "config/control_model.h"
#include "robot/robot_config.h"

namespace sg::sim {

// Throws sg::Error(RobotConfig) "FILE: controller.mode: ..." for an unknown mode.
config::ControllerParameters controllerParameters(const robot::RobotConfig& config);

}  // namespace sg::sim
