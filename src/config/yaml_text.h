#pragma once
// Small pieces of YAML text for the writers (control-point YAML, cuRobo export): scalars
// that read back as the same string or number, and [x, y, z] lists.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace sg::config {

// `text` as a YAML scalar: plain when that reads back as the same string, else double-quoted.
std::string yamlString(const std::string& text);
// "[x, y, z]" with formatDouble numbers.
std::string yamlVector(const Eigen::Vector3d& v);
// A number that PyYAML reads as a float ("0.0", never "0": cuRobo checks isinstance(x, float)).
std::string yamlFloat(double value);
// "[a, b]" of yamlString items / yamlFloat values.
std::string yamlList(const std::vector<std::string>& items);
std::string yamlFloatList(const std::vector<double>& values);

}  // namespace sg::config
