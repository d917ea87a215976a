#include "sphereguard/config/strict_yaml.h"

#include <cmath>
#include <set>

#include "sphereguard/common/error.h"
#include "sphereguard/config/number_text.h"
#include "sphereguard/config/rpy.h"

namespace sg::config::strict {

void fail(const Source& source, const YAML::Mark& mark, const std::string& path, const std::string& what) {
  const std::string element = path.empty() ? "(document)" : path;
  if (!source.with_lines) throw Error(source.kind, source.file, element, what);
  const std::string line = mark.is_null() ? "line ?" : "line " + std::to_string(mark.line + 1);
  throw Error(source.kind, source.file, line + ": " + element, what);
}

std::string childPath(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string indexPath(const std::string& path, size_t index) { return path + "[" + std::to_string(index) + "]"; }

namespace {

const char* kindName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "nothing";
}

// Text of a scalar; `quoted` tells whether it was written in quotes (a string, never a number).
const std::string& scalarText(const Source& source, const YAML::Node& node, const std::string& path, const char* expected,
                              bool& quoted) {
  if (!node.IsScalar()) fail(source, node.Mark(), path, std::string("must be ") + expected + ", got " + kindName(node));
  quoted = node.Tag() == "!";
  return node.Scalar();
}

}  // namespace

MapView::MapView(const Source& source, const YAML::Node& node, std::string path, std::initializer_list<const char*> allowed)
    : MapView(source, node, std::move(path), std::vector<std::string>(allowed.begin(), allowed.end())) {}

MapView::MapView(const Source& source, const YAML::Node& node, std::string path, const std::vector<std::string>& allowed)
    : source_(source), node_(node), path_(std::move(path)) {
  if (!node.IsMap()) fail(source, node.Mark(), path_, std::string("must be a map, got ") + kindName(node));
  std::set<std::string> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) fail(source, key.Mark(), path_, "keys must be plain names");
    const std::string& name = key.Scalar();
    if (!seen.insert(name).second) fail(source, key.Mark(), childPath(path_, name), "duplicate key");
    if (allowed.size() > 0) {
      bool known = false;
      std::string expected;
      for (const std::string& a : allowed) {
        known = known || name == a;
        expected += (expected.empty() ? "" : ", ") + a;
      }
      if (!known) fail(source, key.Mark(), childPath(path_, name), "unknown key (expected one of: " + expected + ")");
    }
    entries_.push_back({name, key, it->second});
  }
}

YAML::Node MapView::required(const std::string& key) const {
  for (const auto& entry : entries_)
    if (entry.key == key) return entry.value;
  fail(source_, node_.Mark(), child(key), "missing (required key)");
}

std::optional<YAML::Node> MapView::optional(const std::string& key) const {
  for (const auto& entry : entries_)
    if (entry.key == key) return entry.value;
  return std::nullopt;
}

MapView anyKeyMap(const Source& source, const YAML::Node& node, const std::string& path) {
  return MapView(source, node, path, {});
}

const YAML::Node& sequence(const Source& source, const YAML::Node& node, const std::string& path) {
  if (!node.IsSequence()) fail(source, node.Mark(), path, std::string("must be a list, got ") + kindName(node));
  return node;
}

void requireLength(const Source& source, const YAML::Node& list, const std::string& path, size_t length,
                   const std::string& what_length) {
  if (list.size() != length)
    fail(source, list.Mark(), path,
         "has " + std::to_string(list.size()) + " entries but must have " + std::to_string(length) + " (" + what_length + ")");
}

std::string string(const Source& source, const YAML::Node& node, const std::string& path) {
  bool quoted = false;
  return scalarText(source, node, path, "a string", quoted);
}

bool boolean(const Source& source, const YAML::Node& node, const std::string& path) {
  bool quoted = false;
  const std::string& text = scalarText(source, node, path, "true or false", quoted);
  if (!quoted && text == "true") return true;
  if (!quoted && text == "false") return false;
  fail(source, node.Mark(), path, "must be true or false, got '" + text + "'");
}

long long integer(const Source& source, const YAML::Node& node, const std::string& path) {
  bool quoted = false;
  const std::string& text = scalarText(source, node, path, "an integer", quoted);
  const auto value = parseInteger(text);
  if (quoted || !value) fail(source, node.Mark(), path, "must be an integer, got '" + text + "'");
  return *value;
}

double number(const Source& source, const YAML::Node& node, const std::string& path) {
  bool quoted = false;
  const std::string& text = scalarText(source, node, path, "a number", quoted);
  const auto value = parseDouble(text);
  if (quoted || !value) fail(source, node.Mark(), path, "must be a number, got '" + text + "'");
  if (std::isnan(*value)) fail(source, node.Mark(), path, "must be a number, got NaN (" + text + ")");
  return *value;
}

double finite(const Source& source, const YAML::Node& node, const std::string& path) {
  const double value = number(source, node, path);
  if (!std::isfinite(value)) fail(source, node.Mark(), path, "must be finite, got " + node.Scalar());
  return value;
}

double positive(const Source& source, const YAML::Node& node, const std::string& path) {
  const double value = finite(source, node, path);
  if (!(value > 0)) fail(source, node.Mark(), path, "must be > 0, got " + node.Scalar());
  return value;
}

double nonNegative(const Source& source, const YAML::Node& node, const std::string& path) {
  const double value = finite(source, node, path);
  if (value < 0) fail(source, node.Mark(), path, "must be >= 0, got " + node.Scalar());
  return value;
}

Eigen::Vector3d vector3(const Source& source, const YAML::Node& node, const std::string& path) {
  if (!node.IsSequence() || node.size() != 3)
    fail(source, node.Mark(), path, std::string("must be a list of 3 numbers [x, y, z], got ") +
                                        (node.IsSequence() ? std::to_string(node.size()) + " entries" : kindName(node)));
  Eigen::Vector3d v;
  for (size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = finite(source, node[i], indexPath(path, i));
  return v;
}

Eigen::Isometry3d pose(const Source& source, const YAML::Node& node, const std::string& path,
                       std::vector<RpyAsRead>* rpy_as_read) {
  const MapView map(source, node, path, {"xyz", "rpy"});
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.translation() = vector3(source, map.required("xyz"), map.child("xyz"));
  const Eigen::Vector3d rpy = vector3(source, map.required("rpy"), map.child("rpy"));
  transform.linear() = rotationFromRpy(rpy);
  if (rpy_as_read != nullptr) rpy_as_read->push_back({transform.linear(), rpy});
  return transform;
}

}  // namespace sg::config::strict
