#include "sim/simulation_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "common/error.h"

namespace sg::sim {
namespace {

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(ErrorKind::RobotConfig, file, "simulation." + key, what);
  }

  void checkKeys(const YAML::Node& node, const std::string& prefix, const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(prefix.empty() ? std::string("") : prefix, "must be a mapping");
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) fail(prefix.empty() ? key : prefix + "." + key, "unknown key");
    }
  }

  double number(const YAML::Node& node, const std::string& key, bool positive) const {
    double value = 0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "must be a number");
    }
    if (!std::isfinite(value)) fail(key, "must be finite");
    if (positive && value <= 0) fail(key, "must be > 0");
    if (!positive && value < 0) fail(key, "must be >= 0");
    return value;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) fail(key, "must be a list of numbers");
    std::vector<double> out;
    for (size_t i = 0; i < node.size(); ++i) {
      double value = 0;
      try {
        value = node[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(key + "[" + std::to_string(i) + "]", "must be a number");
      }
      if (!std::isfinite(value)) fail(key + "[" + std::to_string(i) + "]", "must be finite");
      out.push_back(value);
    }
    return out;
  }

  Eigen::Vector3d point(const YAML::Node& node, const std::string& key) const {
    const std::vector<double> v = numbers(node, key);
    if (v.size() != 3) fail(key, "must be [x, y, z]");
    return {v[0], v[1], v[2]};
  }
};

}  // namespace

SimulationConfig parseSimulationConfig(const std::string& yaml_text, const std::string& file_label) {
  SimulationConfig config;
  Reader r{file_label};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    r.fail("", std::string("not valid YAML: ") + e.what());
  }
  if (!root || root.IsNull()) return config;
  r.checkKeys(root, "",
              {"duration", "orientation", "planner", "home", "same_target", "crossing", "crossing_depth", "crossing_offset", "random"});
  if (root["duration"]) config.duration = r.number(root["duration"], "duration", true);
  if (const YAML::Node o = root["orientation"]) {
    const std::string value = o.IsScalar() ? o.as<std::string>() : "";
    if (value != "free" && value != "hold") r.fail("orientation", "must be free or hold");
    config.hold_orientation = value == "hold";
  }
  if (const YAML::Node p = root["planner"]) {
    r.checkKeys(p, "planner", {"gain", "max_speed", "angular_gain", "max_angular_speed", "tolerance"});
    if (p["gain"]) config.planner.gain = r.number(p["gain"], "planner.gain", true);
    if (p["max_speed"]) config.planner.max_speed = r.number(p["max_speed"], "planner.max_speed", true);
    if (p["angular_gain"]) config.planner.angular_gain = r.number(p["angular_gain"], "planner.angular_gain", false);
    if (p["max_angular_speed"])
      config.planner.max_angular_speed = r.number(p["max_angular_speed"], "planner.max_angular_speed", true);
    if (p["tolerance"]) config.planner.tolerance = r.number(p["tolerance"], "planner.tolerance", true);
  }
  if (const YAML::Node h = root["home"]) {
    if (!h.IsMap()) r.fail("home", "must map arm names to joint lists");
    for (const auto& kv : h) {
      const std::string arm = kv.first.as<std::string>();
      config.home[arm] = r.numbers(kv.second, "home." + arm);
    }
  }
  if (root["same_target"]) config.same_target = r.point(root["same_target"], "same_target");
  if (const YAML::Node c = root["crossing"]) {
    if (!c.IsSequence()) r.fail("crossing", "must be a list of {left: [x, y, z], right: [x, y, z]}");
    for (size_t i = 0; i < c.size(); ++i) {
      const std::string key = "crossing[" + std::to_string(i) + "]";
      r.checkKeys(c[i], key, {"left", "right"});
      if (!c[i]["left"] || !c[i]["right"]) r.fail(key, "needs both left and right");
      config.crossing.push_back({r.point(c[i]["left"], key + ".left"), r.point(c[i]["right"], key + ".right")});
    }
  }
  if (root["crossing_depth"]) config.crossing_depth = r.number(root["crossing_depth"], "crossing_depth", false);
  if (root["crossing_offset"]) config.crossing_offset = r.number(root["crossing_offset"], "crossing_offset", false);
  if (const YAML::Node rs = root["random"]) {
    r.checkKeys(rs, "random", {"conflict_distance", "spread", "clearance"});
    if (rs["conflict_distance"])
      config.random.conflict_distance = r.number(rs["conflict_distance"], "random.conflict_distance", true);
    if (rs["spread"]) config.random.spread = r.number(rs["spread"], "random.spread", true);
    if (rs["clearance"]) config.random.clearance = r.number(rs["clearance"], "random.clearance", false);
  }
  return config;
}

}  // namespace sg::sim
