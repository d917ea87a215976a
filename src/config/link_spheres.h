#pragma once
// A control model's spheres regrouped per link, each in its own link's frame — the shape
// other tools' formats want (cuRobo collision_spheres, spherized URDF).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"

namespace sg::config {

struct LinkSphereList {
  std::string link;
  std::vector<Sphere> spheres;       // centers in the link's frame
};

// Arm spheres (frame spheres as they are, attached links' spheres moved back into their
// link by the inverse offset) then body spheres (by the inverse body-link pose); links in
// order of first appearance.
std::vector<LinkSphereList> spheresPerLink(const ControlModel& model);

}  // namespace sg::config
