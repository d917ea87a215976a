#pragma once
// MoveIt's disabled collision pairs (SRDF <disable_collisions>) from a control model's
// ignored pairs. Our pairs are between moving bodies, each a URDF link with the links fixed
// to it merged in (the hand on the flange); MoveIt checks URDF links one by one, so every link
// with collision geometry of one body is paired with every such link of the other, and the
// links of one body with each other (Adjacent: they are bolted together).
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/config/srdf.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::model {

std::vector<config::DisabledPair> moveitDisabledPairs(const robot::RobotModel& robot, const config::ControlModel& model);

}  // namespace sg::model
