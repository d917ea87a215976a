#pragma once
// cuRobo's sphere format: robot_cfg.kinematics.collision_spheres, link → list of
// {center: [x, y, z], radius} in the link's frame (cuRobo's own robot configs, e.g.
// franka.yml). Export writes a file cuRobo (PyYAML) reads; import reads cuRobo's configs,
// lenient where cuRobo is (negative-radius placeholder spheres are skipped and reported).
#include <filesystem>
#include <string>
#include <vector>

#include "config/control_model.h"
#include "config/link_spheres.h"

namespace sg::config {

// The YAML text: a robot_cfg.kinematics block with collision_link_names and collision_spheres.
std::string toCuroboSpheresYaml(const std::vector<LinkSphereList>& links, const std::string& robot_name);
void writeCuroboSpheres(const std::filesystem::path& path, const ControlModel& model);

struct CuroboSpheres {
  std::vector<LinkSphereList> links;               // in file order
  std::vector<IgnoredPair> self_collision_ignore;  // reason "user"; names not checked here
  std::vector<std::string> warnings;               // placeholders skipped, odd entries
};

// Reads robot_cfg.kinematics.collision_spheres (or a top-level collision_spheres; a string
// there names a spheres file relative to this one, as cuRobo allows) and, when present,
// robot_cfg.kinematics.self_collision_ignore. Throws sg::Error(ControlYaml) with file, line
// and element for what cannot be read.
CuroboSpheres readCuroboSpheres(const std::filesystem::path& path);

}  // namespace sg::config
