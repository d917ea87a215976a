#include "sphereguard/sim/simulation_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "sphereguard/common/error.h"
#include "sphereguard/sim/config_section_reader.h"

namespace sg::sim {
SimulationConfig parseSimulationConfig(const std::string& yaml_text, const std::string& file_label) {
  SimulationConfig config;
  const ConfigSectionReader r{file_label, "simulation"};
  const YAML::Node root = r.load(yaml_text);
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
