#include "sim/controller_settings.h"

#include "common/error.h"
#include "config/control_yaml.h"

namespace sg::sim {

config::ControllerParameters controllerParameters(const robot::RobotConfig& config) {
  const robot::ControllerSettings& c = config.controller;
  config::ControllerParameters p;
  p.rate_hz = c.rate_hz;
  p.v_max = c.v_max;
  p.alpha = c.alpha;
  p.rho = config.repulsion_threshold;
  p.damping = c.damping;
  if (!config::parseControllerMode(c.mode, p.mode))
    throw Error(ErrorKind::RobotConfig, config.file.string(), "controller.mode",
                "unknown controller mode '" + c.mode + "' (expected paper or guarded)");
  p.beta_guard = c.beta_guard;
  p.guard_clearance = c.guard_clearance;
  p.null_space_repulsion = c.null_space_repulsion;
  p.all_active_pairs = c.all_active_pairs;
  p.intra_arm_pairs = c.intra_arm_pairs;
  p.body_pairs = c.body_pairs;
  return p;
}

}  // namespace sg::sim
