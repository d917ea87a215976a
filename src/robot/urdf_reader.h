#pragma once
// Reads a URDF file into plain structs: links in tree order (parents first, children in
// document order), joints, and each link's collision/visual elements with their origins,
// scales and primitive sizes (meshes are not loaded here, see RobotModel::load).
//
// The XML is first checked for structure with precise, line-numbered messages (malformed
// XML, missing names, unknown links, a link with two parents, two roots, joint loops),
// then parsed by urdfdom, whose own complaints are captured into the error message instead
// of being printed to the console. Throws sg::Error(Urdf) "FILE: ELEMENT: what".
#include <filesystem>
#include <string>
#include <vector>

#include "sphereguard/robot/robot_model.h"

namespace sg::robot {

struct UrdfDescription {
  std::string robot_name;
  std::string root_link;
  std::vector<Link> links;    // tree order; geometry elements without meshes
  std::vector<Joint> joints;  // in the order of the links they move (tree order)
};

UrdfDescription readUrdf(const std::filesystem::path& file);
// Same from XML text; `file` only names the source in error messages.
UrdfDescription parseUrdf(const std::string& xml, const std::string& file);

}  // namespace sg::robot
