#include "sphereguard/config/curobo_spheres.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/curobo_sphere_nodes.h"
#include "sphereguard/config/number_text.h"
#include "sphereguard/config/strict_yaml.h"
#include "sphereguard/config/yaml_text.h"

namespace sg::config {

using strict::fail;
using strict::indexPath;
using strict::Source;

YAML::Node loadCuroboYaml(const Source& source, const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(source, e.mark, "(syntax)", "malformed YAML: " + e.msg);
  }
}

// cuRobo's files quote keys ("center": ...) and write numbers plainly; read numbers leniently
// with our own parser so that "0.03 #0.07" style comments and ints both work.
double curoboNumber(const Source& source, const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) fail(source, node.Mark(), path, "must be a number");
  const auto value = parseDouble(node.Scalar());
  if (!value || !std::isfinite(*value)) fail(source, node.Mark(), path, "must be a finite number, got '" + node.Scalar() + "'");
  return *value;
}

void readCuroboSphereMap(const Source& source, const YAML::Node& map, const std::string& path, CuroboSpheres& out) {
  if (!map.IsMap()) fail(source, map.Mark(), path, "must be a map link → list of {center, radius}");
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string link = it->first.Scalar();
    const std::string link_path = path + "." + link;
    LinkSphereList list{link, {}};
    const YAML::Node spheres = it->second;
    if (spheres.IsNull()) {
      out.warnings.push_back(source.file + ": " + link_path + ": no spheres listed");
      continue;
    }
    if (!spheres.IsSequence()) fail(source, spheres.Mark(), link_path, "must be a list of {center, radius}");
    for (size_t i = 0; i < spheres.size(); ++i) {
      const std::string sphere_path = indexPath(link_path, i);
      const YAML::Node sphere = spheres[i];
      if (!sphere.IsMap() || !sphere["center"].IsDefined() || !sphere["radius"].IsDefined())
        fail(source, sphere.Mark(), sphere_path, "must be {center: [x, y, z], radius: r}");
      const YAML::Node center = sphere["center"];
      if (!center.IsSequence() || center.size() != 3)
        fail(source, center.Mark(), sphere_path + ".center", "must be a list of 3 numbers");
      Sphere s;
      for (size_t d = 0; d < 3; ++d) s.center[static_cast<int>(d)] = curoboNumber(source, center[d], indexPath(sphere_path + ".center", d));
      s.radius = curoboNumber(source, sphere["radius"], sphere_path + ".radius");
      if (s.radius <= 0) {
        // cuRobo pads sphere tensors with radius < 0 entries that it never checks.
        out.warnings.push_back(source.file + ": line " + std::to_string(sphere.Mark().line + 1) + ": " + sphere_path +
                               ".radius: " + formatDouble(s.radius) + " is a placeholder (<= 0): skipped");
        continue;
      }
      list.spheres.push_back(s);
    }
    if (list.spheres.empty()) {
      out.warnings.push_back(source.file + ": " + link_path + ": no usable sphere: link skipped");
      continue;
    }
    out.links.push_back(std::move(list));
  }
}

void readCuroboIgnoreMap(const Source& source, const YAML::Node& map, const std::string& path, CuroboSpheres& out) {
  if (!map.IsMap()) fail(source, map.Mark(), path, "must be a map link → list of links");
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string link = it->first.Scalar();
    const YAML::Node others = it->second;
    if (others.IsNull()) continue;
    if (!others.IsSequence()) fail(source, others.Mark(), path + "." + link, "must be a list of link names");
    for (size_t i = 0; i < others.size(); ++i) {
      if (!others[i].IsScalar()) fail(source, others[i].Mark(), indexPath(path + "." + link, i), "must be a link name");
      out.self_collision_ignore.push_back({link, others[i].Scalar(), "user"});
    }
  }
}

std::string toCuroboSpheresYaml(const std::vector<LinkSphereList>& links, const std::string& robot_name) {
  std::string out;
  out += "# Collision spheres of " + robot_name + " for cuRobo, written by sphereguard export --format curobo-spheres.\n";
  out += "# A robot config names this file as collision_spheres: FILE (cuRobo resolves it under its\n";
  out += "# content/configs/robot folder).\n";
  out += "collision_spheres:" + std::string(links.empty() ? " {}" : "") + "\n";
  for (const auto& link : links) {
    out += "  " + yamlString(link.link) + ":\n";
    for (const auto& sphere : link.spheres)
      out += "    - center: " + yamlVector(sphere.center) + "\n      radius: " + formatDouble(sphere.radius) + "\n";
  }
  return out;
}

CuroboVersion parseCuroboVersion(const std::string& text) {
  if (text == "2" || text == "2.0") return CuroboVersion::V2;
  if (text == "0.7") return CuroboVersion::V07;
  throw Error(ErrorKind::Usage, "--curobo-version", text, "expected 2 or 0.7");
}


std::string toCuroboRobotConfigYaml(const CuroboRobotConfig& c, CuroboVersion version) {
  const bool v2 = version == CuroboVersion::V2;
  const std::string in = "    ";
  std::string out;
  out += "# cuRobo " + std::string(v2 ? "v2" : "v0.7") + " robot config of " + c.robot_name +
         ", written by sphereguard export --format curobo.\n";
  out += "# Spheres in each URDF link's own frame; joints outside the arms locked where sphereguard holds them.\n";
  out += "robot_cfg:\n  kinematics:\n";
  if (v2) out += in + "format_version: 2.0\n";
  out += in + "urdf_path: " + yamlString(c.urdf_path) + "\n";
  out += in + "asset_root_path: " + yamlString(c.asset_root_path) + "\n";
  out += in + "base_link: " + yamlString(c.base_link) + "\n";
  if (v2) {
    out += in + "tool_frames: " + yamlList(c.tool_frames) + "\n";
  } else {
    out += in + "ee_link: " + yamlString(c.tool_frames.empty() ? c.base_link : c.tool_frames.front()) + "\n";
    out += in + "link_names: " + yamlList(c.tool_frames) + "\n";
  }
  std::vector<std::string> names;
  for (const auto& link : c.spheres) names.push_back(link.link);
  out += in + "collision_link_names: " + yamlList(names) + "\n";
  out += in + "collision_spheres:" + std::string(c.spheres.empty() ? " {}" : "") + "\n";
  for (const auto& link : c.spheres) {
    out += in + "  " + yamlString(link.link) + ":\n";
    for (const auto& sphere : link.spheres)
      out += in + "    - center: " + yamlVector(sphere.center) + "\n" + in + "      radius: " + formatDouble(sphere.radius) + "\n";
  }
  out += in + "collision_sphere_buffer: " + yamlFloat(c.collision_sphere_buffer) + "\n";
  out += in + "self_collision_buffer:" + std::string(c.self_collision_buffer.empty() ? " {}" : "") + "\n";
  for (const auto& [link, buffer] : c.self_collision_buffer) out += in + "  " + yamlString(link) + ": " + yamlFloat(buffer) + "\n";
  out += in + "self_collision_ignore:" + std::string(c.self_collision_ignore.empty() ? " {}" : "") + "\n";
  for (const auto& [link, others] : c.self_collision_ignore) out += in + "  " + yamlString(link) + ": " + yamlList(others) + "\n";
  out += in + "lock_joints:" + std::string(c.lock_joints.empty() ? " {}" : "") + "\n";
  for (const auto& [joint, position] : c.lock_joints) out += in + "  " + yamlString(joint) + ": " + yamlFloat(position) + "\n";
  const std::vector<double> ones(c.joint_names.size(), 1.0);
  out += in + "cspace:\n";
  out += in + "  joint_names: " + yamlList(c.joint_names) + "\n";
  out += in + "  " + (v2 ? "default_joint_position" : "retract_config") + ": " + yamlFloatList(c.default_joint_position) + "\n";
  out += in + "  null_space_weight: " + yamlFloatList(ones) + "\n";
  out += in + "  cspace_distance_weight: " + yamlFloatList(ones) + "\n";
  out += in + "  max_acceleration: " + yamlFloat(c.max_acceleration) + "\n";
  out += in + "  max_jerk: " + yamlFloat(c.max_jerk) + "\n";
  return out;
}

CuroboSpheres readCuroboSpheres(const std::filesystem::path& path) {
  const Source source{path.string()};
  const YAML::Node root = loadCuroboYaml(source, readFile(path));
  if (!root.IsMap()) fail(source, root.Mark(), "", "must be a cuRobo robot config (a map)");
  CuroboSpheres out;
  // Lookups on const nodes only: yaml-cpp's operator[] on a mutable node inserts keys.
  std::optional<YAML::Node> kinematics;
  std::optional<YAML::Node> found;
  std::string spheres_path = "collision_spheres";
  const YAML::Node robot_cfg = root["robot_cfg"];
  // Absent keys of a const node are invalid nodes: ask IsDefined() before anything else.
  if (robot_cfg.IsDefined() && robot_cfg.IsMap() && robot_cfg["kinematics"].IsDefined() &&
      robot_cfg["kinematics"].IsMap()) {
    kinematics = robot_cfg["kinematics"];
    if (kinematics->operator[]("collision_spheres").IsDefined()) {
      found = kinematics->operator[]("collision_spheres");
      spheres_path = "robot_cfg.kinematics.collision_spheres";
    }
  }
  if (!found && root["collision_spheres"].IsDefined()) found = root["collision_spheres"];
  if (!found) fail(source, root.Mark(), "robot_cfg.kinematics.collision_spheres", "missing");
  const YAML::Node spheres = *found;
  if (spheres.IsScalar()) {
    const std::filesystem::path other = path.parent_path() / spheres.Scalar();
    const CuroboSpheres inner = readCuroboSpheres(other);
    out.links = inner.links;
    out.warnings = inner.warnings;
  } else {
    readCuroboSphereMap(source, spheres, spheres_path, out);
  }
  if (kinematics) {
    const YAML::Node kin = *kinematics;
    if (kin["self_collision_ignore"].IsDefined())
      readCuroboIgnoreMap(source, kin["self_collision_ignore"], "robot_cfg.kinematics.self_collision_ignore", out);
  }
  return out;
}

}  // namespace sg::config
