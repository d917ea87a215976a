#pragma once
// Names for the arms RobotModel::proposeArms finds on a robot nobody configured, taken the
// way the robot names them: the links and joints of each chain say "left"/"right" (as a
// word, or as an `l`/`r` token: `l_shoulder`, `arm_r_link2`, `left_elbow`). When the names
// say nothing, or say the same side for both arms, the side follows REP 103 (+y is left,
// judged where each arm's first joint sits at the zero pose, then at its tip). One arm is
// "arm"; more than two are "arm1", "arm2", ... unless their names tell them apart.
#include <string>
#include <vector>

#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::robot {

struct NamedArm {
  ArmSpec spec;           // name, base, tip and proposed tool frame
  int movable_joints = 0;
  std::string evidence;   // why this name: "7 of 16 names on the chain say left (left_s0, ...)" or "+y at zero pose (REP 103)"
};

// Two arms come left first. Each gets the tool frame proposeToolFrame finds.
std::vector<NamedArm> proposeNamedArms(const RobotModel& model);

// The link fixed (directly or through fixed joints) to `tip` that names itself a tool frame
// ("tool0", "*_tcp"), else an end effector ("ee_link"), a grasp frame, a gripper or hand,
// a flange (deepest of the best kind); else the end of a single chain of fixed links;
// else "" (the tip is the tool).
std::string proposeToolFrame(const RobotModel& model, const std::string& tip);

// "left", "right" or "" for one link or joint name (exposed for the tests).
std::string sideNamedBy(const std::string& name);

}  // namespace sg::robot
