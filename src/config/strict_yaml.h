#pragma once
// Strict access to a yaml-cpp document: every failure becomes sg::Error(ControlYaml)
// "FILE: line N: ELEMENT.PATH: what" (or what the Source asks for), and maps reject keys
// they do not expect. Internal to sphereguard (yaml-cpp types appear here): not for
// runtime users.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sphereguard/common/error.h"
#include "sphereguard/config/control_document.h"

namespace sg::config::strict {

struct Source {
  std::string file;  // label used in messages
  // A robot config (configs/*.yaml) shares the controller reader with the control-point
  // YAML but keeps its own error class and message form, "FILE: KEY: what" without lines,
  // like every other robot config error.
  ErrorKind kind = ErrorKind::ControlYaml;
  bool with_lines = true;  // "line N: " before the element path
};

[[noreturn]] void fail(const Source& source, const YAML::Mark& mark, const std::string& path, const std::string& what);

std::string childPath(const std::string& path, const std::string& key);
std::string indexPath(const std::string& path, size_t index);

// A map whose keys are checked against a fixed list on construction (unknown and duplicate
// keys fail there, at the key's line).
class MapView {
 public:
  MapView(const Source& source, const YAML::Node& node, std::string path, std::initializer_list<const char*> allowed);
  // The same with a key list built at run time (empty: any key).
  MapView(const Source& source, const YAML::Node& node, std::string path, const std::vector<std::string>& allowed);

  YAML::Node required(const std::string& key) const;  // fails at the map's line when absent
  std::optional<YAML::Node> optional(const std::string& key) const;
  // Entries in document order (key text, key node, value node), for name → value maps.
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
  };
  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& path() const { return path_; }
  std::string child(const std::string& key) const { return childPath(path_, key); }

 private:
  const Source& source_;
  YAML::Node node_;
  std::string path_;
  std::vector<Entry> entries_;
};

// A map with any keys (names of arms): only checks it is a map without duplicate keys.
MapView anyKeyMap(const Source& source, const YAML::Node& node, const std::string& path);

const YAML::Node& sequence(const Source& source, const YAML::Node& node, const std::string& path);
void requireLength(const Source& source, const YAML::Node& sequence, const std::string& path, size_t length,
                   const std::string& what_length);

std::string string(const Source& source, const YAML::Node& node, const std::string& path);
bool boolean(const Source& source, const YAML::Node& node, const std::string& path);
long long integer(const Source& source, const YAML::Node& node, const std::string& path);
double number(const Source& source, const YAML::Node& node, const std::string& path);  // may be ±inf, never NaN
double finite(const Source& source, const YAML::Node& node, const std::string& path);
double positive(const Source& source, const YAML::Node& node, const std::string& path);
double nonNegative(const Source& source, const YAML::Node& node, const std::string& path);
Eigen::Vector3d vector3(const Source& source, const YAML::Node& node, const std::string& path);  // finite entries
// {xyz, rpy}; when `rpy_as_read` is given, the rpy read and the matrix made of it are appended.
Eigen::Isometry3d pose(const Source& source, const YAML::Node& node, const std::string& path,
                       std::vector<RpyAsRead>* rpy_as_read = nullptr);

}  // namespace sg::config::strict
