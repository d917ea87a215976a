#pragma once
// Reads one section of a robot config (simulation:, tuning:) with messages of the form
// "FILE: SECTION.KEY: what". Internal to the sim library's config parsers.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <set>
#include <string>
#include <vector>

namespace sg::sim {

struct ConfigSectionReader {
  std::string file;     // names the config in messages
  std::string section;  // "simulation", "tuning"

  // sg::Error(RobotConfig) "FILE: SECTION.KEY: what" (KEY "" names the section).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // The section's text as YAML; a null node when it is empty.
  YAML::Node load(const std::string& yaml_text) const;
  void checkKeys(const YAML::Node& node, const std::string& prefix, const std::set<std::string>& allowed) const;
  double finite(const YAML::Node& node, const std::string& key) const;
  // finite and > 0 (positive) or >= 0.
  double number(const YAML::Node& node, const std::string& key, bool positive) const;
  std::vector<double> numbers(const YAML::Node& node, const std::string& key) const;
  Eigen::Vector3d point(const YAML::Node& node, const std::string& key) const;
};

}  // namespace sg::sim
