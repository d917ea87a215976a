#pragma once
// A robot config for a robot nobody configured (`sphereguard init`): the arms sphereguard
// proposes and how it named them, their tool frames, the links it fits as body links, a home
// pose where no arm pair repels (two arms; searched on coarse mesh-slice spheres), and the
// default margins and controller, written as commented YAML for the user to edit. Every
// value is one the other commands would have chosen without a config. In sim because the
// home pose is a simulation search.
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/robot/arm_naming.h"
#include "sphereguard/robot/robot_model.h"
#include "sphereguard/sim/home_search.h"

namespace sg::sim {

struct RobotConfigDraft {
  std::vector<robot::NamedArm> arms;
  std::vector<std::string> body_links;
  std::optional<HomeSearch> home;  // two arms only
  std::string text;                // the config file; it reads back as a valid config of the robot
};

// `source`: the URDF as the header comment names it; `urdf_recorded`: its path as the config
// records it (relative to the config's folder); `config_label`: the name errors give the
// config. Throws sg::Error(Arm) when the URDF has no chain of >= 6 movable joints.
RobotConfigDraft draftRobotConfig(const robot::RobotModel& model, const std::string& source,
                                  const std::string& urdf_recorded, const std::string& config_label);

}  // namespace sg::sim
