#include "sphereguard/sim/config_section_reader.h"

#include <cmath>

#include "sphereguard/common/error.h"

namespace sg::sim {

void ConfigSectionReader::fail(const std::string& key, const std::string& what) const {
  throw Error(ErrorKind::RobotConfig, file, key.empty() ? section : section + "." + key, what);
}

YAML::Node ConfigSectionReader::load(const std::string& yaml_text) const {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    fail("", std::string("not valid YAML: ") + e.what());
  }
}

void ConfigSectionReader::checkKeys(const YAML::Node& node, const std::string& prefix,
                                    const std::set<std::string>& allowed) const {
  if (!node.IsMap()) fail(prefix, "must be a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) fail(prefix.empty() ? key : prefix + "." + key, "unknown key");
  }
}

double ConfigSectionReader::finite(const YAML::Node& node, const std::string& key) const {
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "must be a number");
  }
  if (!std::isfinite(value)) fail(key, "must be finite");
  return value;
}

double ConfigSectionReader::number(const YAML::Node& node, const std::string& key, bool positive) const {
  const double value = finite(node, key);
  if (positive && value <= 0) fail(key, "must be > 0");
  if (!positive && value < 0) fail(key, "must be >= 0");
  return value;
}

std::vector<double> ConfigSectionReader::numbers(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence()) fail(key, "must be a list of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < node.size(); ++i) out.push_back(finite(node[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

Eigen::Vector3d ConfigSectionReader::point(const YAML::Node& node, const std::string& key) const {
  const std::vector<double> v = numbers(node, key);
  if (v.size() != 3) fail(key, "must be [x, y, z]");
  return {v[0], v[1], v[2]};
}

}  // namespace sg::sim
