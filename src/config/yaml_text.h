#pragma once
// Small pieces of YAML text for the writers (control-point YAML, cuRobo export): scalars
// that read back as the same string or number, and [x, y, z] lists.
#include <Eigen/Core>
#include <string>

namespace sg::config {

// `text` as a YAML scalar: plain when that reads back as the same string, else double-quoted.
std::string yamlString(const std::string& text);
// "[x, y, z]" with formatDouble numbers.
std::string yamlVector(const Eigen::Vector3d& v);

}  // namespace sg::config
