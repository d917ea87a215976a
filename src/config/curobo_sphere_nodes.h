#pragma once
// The pieces of cuRobo's YAML that its robot configs and XRDF share, read from parsed nodes:
// the sphere map (link → list of {center, radius}) and the ignore map (link → links). Used
// by curobo_spheres.cpp and xrdf.cpp; not installed (yaml-cpp types in the signatures).
#include <yaml-cpp/yaml.h>

#include <string>

#include "sphereguard/config/curobo_spheres.h"
#include "sphereguard/config/strict_yaml.h"

namespace sg::config {

// Parses `text`; malformed YAML is sg::Error(ControlYaml) naming the file and line.
YAML::Node loadCuroboYaml(const strict::Source& source, const std::string& text);

// A number as cuRobo writes them (ints too), finite.
double curoboNumber(const strict::Source& source, const YAML::Node& node, const std::string& path);

// Appends the map's links with their spheres to out.links; radius <= 0 (cuRobo's
// placeholders) and empty links are skipped with a warning in out.warnings.
void readCuroboSphereMap(const strict::Source& source, const YAML::Node& map, const std::string& path,
                         CuroboSpheres& out);

// Appends each listed pair to out.self_collision_ignore (reason "user").
void readCuroboIgnoreMap(const strict::Source& source, const YAML::Node& map, const std::string& path,
                         CuroboSpheres& out);

}  // namespace sg::config
