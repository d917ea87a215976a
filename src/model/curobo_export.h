#pragma once
// A complete cuRobo robot config (config::CuroboRobotConfig) from a control model and its
// robot: the spheres split back onto the URDF links they cover, the base link that reaches
// every one of them, the joints outside the arms locked, the ignored pairs as
// self_collision_ignore. Loader rules it follows: docs/curobo.md.
#include <string>
#include <vector>

#include "sphereguard/config/control_document.h"
#include "sphereguard/config/curobo_spheres.h"
#include "sphereguard/config/xrdf.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::model {

// The links of `body_link`'s rigid body (itself and the links fixed to it) that have geometry
// of `kind` in the URDF. Throws sg::Error(Urdf) when the URDF has no such link.
std::vector<std::string> bodyLinksWithGeometry(const robot::RobotModel& robot, const std::string& body_link,
                                               robot::GeometryKind kind);

// Our spheres sit on moving bodies, each a URDF link with the links fixed to it merged in
// (the Panda's hand on panda_link7). Each sphere goes back to the link of that body whose
// geometry is nearest its center, in that link's frame; links without geometry get none.
std::vector<config::LinkSphereList> spheresOnUrdfLinks(const robot::RobotModel& robot, const config::ControlDocument& model);

config::CuroboRobotConfig curoboRobotConfig(const robot::RobotModel& robot, const config::ControlDocument& model);

// The same description as XRDF: the c-space (the arms' joints with their acceleration limits)
// and every default position in the URDF file's joint order, which cuRobo's XRDF converter
// pairs by position; jerk limits are cuRobo's default (URDF and our model have none).
config::XrdfDescription xrdfDescription(const robot::RobotModel& robot, const config::ControlDocument& model);

}  // namespace sg::model
