#include "xrdf_converter_emulation.h"

#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace sg::test {
namespace {

bool plainNumber(const YAML::Node& n) {
  // PyYAML: a quoted scalar is a str (yaml-cpp tags quoted scalars "!"), a plain one a number
  // when it looks like one.
  return n.IsScalar() && n.Tag() != "!" &&
         std::regex_match(n.Scalar(), std::regex(R"([-+]?([0-9]*\.[0-9]*|[0-9]+)([eE][-+]?[0-9]+)?)"));
}
bool plainInt(const YAML::Node& n) { return n.IsScalar() && n.Tag() != "!" && std::regex_match(n.Scalar(), std::regex("[-+]?[0-9]+")); }

// The URDF's actuated joints (not fixed, not mimic) in <joint> document order, as cuRobo's
// parser lists them (get_actuated_joint_names).
std::vector<std::string> actuatedJointsInFileOrder(const std::string& urdf_text, const urdf::ModelInterface& model) {
  std::vector<std::string> out;
  const std::regex joint_tag(R"re(<joint\s[^>]*name\s*=\s*"([^"]+)")re");
  for (auto it = std::sregex_iterator(urdf_text.begin(), urdf_text.end(), joint_tag); it != std::sregex_iterator(); ++it) {
    const auto joint = model.getJoint((*it)[1]);
    if (!joint || joint->type == urdf::Joint::FIXED || joint->mimic) continue;
    out.push_back(joint->name);
  }
  return out;
}

}  // namespace

XrdfConversion convertXrdfLikeCurobo(const std::string& xrdf_text, const std::string& file_name,
                                     const std::string& urdf_path, CuroboLoader loader) {
  XrdfConversion out;
  auto& errors = out.errors;
  const std::string extension = file_name.size() >= 5 ? file_name.substr(file_name.size() - 5) : "";
  if (extension != ".xrdf" && extension != ".XRDF")
    errors.push_back("not treated as XRDF: the file name does not end in .xrdf (config_io / util_file)");
  if (urdf_path.empty()) errors.push_back("ValueError: content_path.robot_urdf_absolute_path or robot_urdf_file is required.");
  YAML::Node x;
  try {
    x = YAML::Load(xrdf_text);
  } catch (const YAML::Exception& e) {
    errors.push_back("yaml: " + e.msg);
    return out;
  }
  auto required = [&](const YAML::Node& parent, const std::string& key) {
    if (!parent.IsMap() || !parent[key]) {
      errors.push_back("ValueError: " + key + " key not found in xrdf");
      return false;
    }
    return true;
  };
  if (!required(x, "format")) return out;
  if (x["format"].Scalar() != "xrdf") errors.push_back("ValueError: format is not xrdf");
  if (required(x, "format_version") && !plainNumber(x["format_version"]))
    errors.push_back("TypeError: '>' not supported between str and float (format_version must be a number)");

  std::ifstream in(urdf_path);
  std::stringstream text;
  text << in.rdbuf();
  const auto model = in ? urdf::parseURDF(text.str()) : nullptr;
  if (!model) {
    errors.push_back("the URDF " + urdf_path + " cannot be read or parsed");
    return out;
  }
  const std::vector<std::string> actuated = actuatedJointsInFileOrder(text.str(), *model);

  // Collision: the named group's spheres, both sections naming the same group.
  YAML::Node spheres;
  if (!x["collision"]) {
    errors.push_back("KeyError: 'collision_spheres' (no collision section: load_robot_yaml indexes it)");
  } else {
    const YAML::Node c = x["collision"];
    if (required(c, "geometry")) {
      const std::string group = c["geometry"].Scalar();
      if (!x["geometry"] || !x["geometry"][group]) errors.push_back("KeyError: '" + group + "' (geometry group)");
      else if (!x["geometry"][group]["spheres"]) errors.push_back("ValueError: spheres key not found in xrdf");
      else spheres = x["geometry"][group]["spheres"];
      if (!x["self_collision"]) {
        errors.push_back("ValueError: self_collision key not found in xrdf");
      } else {
        const YAML::Node sc = x["self_collision"];
        if (!sc["geometry"]) errors.push_back("KeyError: 'geometry' (self_collision)");
        else if (sc["geometry"].Scalar() != group) errors.push_back("ValueError: self_collision geometry does not match collision geometry");
        required(sc, "ignore");
        if (sc["ignore"] && !sc["ignore"].IsMap()) errors.push_back("AttributeError: self_collision.ignore must be a map (.keys())");
        if (sc["buffer_distance"] && !sc["buffer_distance"].IsMap()) errors.push_back("AttributeError: self_collision.buffer_distance must be a map (.copy())");
      }
    }
    if (c["buffer_distance"] && plainInt(c["buffer_distance"]))
      errors.push_back("TypeError: argument of type 'int' is not iterable (collision.buffer_distance must be a float or a map)");
  }

  // Tool frames, c-space, defaults.
  std::vector<std::string> tool_frames;
  if (required(x, "tool_frames")) {
    if (!x["tool_frames"].IsSequence() || x["tool_frames"].size() == 0) errors.push_back("tool_frames must be a non-empty list");
    else for (const auto& f : x["tool_frames"]) tool_frames.push_back(f.Scalar());
  }
  const bool has_defaults = required(x, "default_joint_positions");
  if (has_defaults && !x["default_joint_positions"].IsMap()) errors.push_back("default_joint_positions must be a map");
  std::vector<std::string> cspace;
  YAML::Node acceleration, jerk;
  if (required(x, "cspace")) {
    const YAML::Node cs = x["cspace"];
    if (required(cs, "joint_names")) for (const auto& n : cs["joint_names"]) cspace.push_back(n.Scalar());
    if (required(cs, "acceleration_limits")) acceleration = cs["acceleration_limits"];
    if (required(cs, "jerk_limits")) jerk = cs["jerk_limits"];
    for (const YAML::Node* limits : {&acceleration, &jerk}) {
      if (!*limits) continue;
      if (!limits->IsSequence() || limits->size() == 0) errors.push_back("ValueError: max() arg is an empty sequence (limits)");
      else if (limits->size() < cspace.size()) errors.push_back("IndexError: acceleration/jerk limits shorter than joint_names");
      else if (limits->size() > cspace.size()) errors.push_back("acceleration/jerk limits longer than joint_names: values shift onto locked joints");
    }
    for (const auto& j : cspace)
      if (std::find(actuated.begin(), actuated.end(), j) == actuated.end())
        errors.push_back("ValueError: cspace_distance_weight shape does not match (" + j + " is not an actuated, non-mimic URDF joint)");
  }
  auto defaultOf = [&](const std::string& joint) {
    const YAML::Node d = has_defaults && x["default_joint_positions"].IsMap() ? x["default_joint_positions"][joint] : YAML::Node();
    return d && plainNumber(d) ? std::stod(d.Scalar()) : 0.0;
  };
  // As the converter does: defaults in URDF order, then paired with cspace by position.
  std::vector<double> collected;
  for (const auto& j : actuated)
    if (std::find(cspace.begin(), cspace.end(), j) != cspace.end()) collected.push_back(defaultOf(j));
  for (size_t i = 0; i < cspace.size() && i < collected.size(); ++i) out.active_defaults.push_back({cspace[i], collected[i]});
  for (const auto& j : actuated)
    if (std::find(cspace.begin(), cspace.end(), j) == cspace.end()) out.lock_joints.push_back({j, defaultOf(j)});

  // Modifiers.
  std::string base = model->getRoot()->name;
  if (x["modifiers"]) {
    if (!x["modifiers"].IsSequence()) errors.push_back("modifiers must be a list");
    else
      for (const auto& m : x["modifiers"]) {
        if (!m.IsMap() || m.size() != 1) {
          errors.push_back("ValueError: Each modifier should have only one key");
          continue;
        }
        const std::string type = m.begin()->first.Scalar();
        if (type == "set_base_frame") base = m.begin()->second.Scalar();
        if (type == "add_frame") {
          const YAML::Node f = m.begin()->second;
          for (const char* key : {"frame_name", "parent_frame_name", "joint_name", "joint_type", "fixed_transform"})
            if (!f[key]) errors.push_back(std::string("KeyError: '") + key + "' (add_frame)");
          if (f["joint_type"] && f["joint_type"].Scalar() != "FIXED") errors.push_back("KeyError: joint_type " + f["joint_type"].Scalar() + " (must be FIXED)");
        }
      }
  }
  if (!errors.empty()) return out;

  // The robot config it builds (robot_cfg.kinematics), in the loader's keys.
  const bool v2 = loader == CuroboLoader::V2;
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "robot_cfg" << YAML::Value << YAML::BeginMap << YAML::Key << "kinematics" << YAML::Value
    << YAML::BeginMap;
  e << YAML::Key << "urdf_path" << YAML::Value << urdf_path;
  e << YAML::Key << "base_link" << YAML::Value << base;
  if (v2) {
    e << YAML::Key << "tool_frames" << YAML::Value << YAML::Flow << tool_frames;
  } else {
    e << YAML::Key << "ee_link" << YAML::Value << tool_frames.front();
    if (tool_frames.size() > 1) e << YAML::Key << "link_names" << YAML::Value << YAML::Flow << tool_frames;
  }
  std::vector<std::string> links;
  for (const auto& entry : spheres) links.push_back(entry.first.Scalar());
  e << YAML::Key << "collision_link_names" << YAML::Value << YAML::Flow << links;
  e << YAML::Key << "collision_spheres" << YAML::Value << spheres;
  e << YAML::Key << "collision_sphere_buffer" << YAML::Value;
  if (x["collision"]["buffer_distance"]) e << x["collision"]["buffer_distance"];
  else e << "0.0";
  e << YAML::Key << "self_collision_ignore" << YAML::Value << x["self_collision"]["ignore"];
  e << YAML::Key << "self_collision_buffer" << YAML::Value;
  if (x["self_collision"]["buffer_distance"]) e << x["self_collision"]["buffer_distance"];
  else e << YAML::BeginMap << YAML::EndMap;
  e << YAML::Key << "lock_joints" << YAML::Value << YAML::BeginMap;
  for (const auto& [j, v] : out.lock_joints) e << YAML::Key << j << YAML::Value << std::to_string(v);
  e << YAML::EndMap;
  std::vector<std::string> names = cspace;
  std::vector<std::string> positions, ones, accelerations, jerks;
  for (const auto& [j, v] : out.active_defaults) positions.push_back(std::to_string(v));
  for (const auto& [j, v] : out.lock_joints) {
    names.push_back(j);
    positions.push_back(std::to_string(v));
  }
  double max_acc = 0, max_jerk = 0;
  for (const auto& a : acceleration) {
    accelerations.push_back(a.Scalar());
    max_acc = std::max(max_acc, std::stod(a.Scalar()));
  }
  for (const auto& j : jerk) {
    jerks.push_back(j.Scalar());
    max_jerk = std::max(max_jerk, std::stod(j.Scalar()));
  }
  for (size_t i = 0; i < out.lock_joints.size(); ++i) {
    accelerations.push_back(std::to_string(max_acc));
    jerks.push_back(std::to_string(max_jerk));
  }
  ones.assign(names.size(), "1.0");
  e << YAML::Key << "cspace" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "joint_names" << YAML::Value << YAML::Flow << names;
  e << YAML::Key << (v2 ? "default_joint_position" : "retract_config") << YAML::Value << YAML::Flow << positions;
  e << YAML::Key << "null_space_weight" << YAML::Value << YAML::Flow << ones;
  e << YAML::Key << "cspace_distance_weight" << YAML::Value << YAML::Flow << ones;
  e << YAML::Key << "max_acceleration" << YAML::Value << YAML::Flow << accelerations;
  e << YAML::Key << "max_jerk" << YAML::Value << YAML::Flow << jerks;
  e << YAML::EndMap << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  out.robot_config = std::string(e.c_str()) + "\n";
  return out;
}

}  // namespace sg::test
