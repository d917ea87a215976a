#include "sphereguard/config/xrdf.h"

#include "sphereguard/common/atomic_file.h"
#include "sphereguard/config/curobo_sphere_nodes.h"
#include "sphereguard/config/number_text.h"
#include "sphereguard/config/yaml_text.h"

namespace sg::config {

using strict::fail;
using strict::Source;

std::string toXrdfYaml(const XrdfDescription& d) {
  std::string out;
  out += "# XRDF of " + d.robot_name + " (cuRobo / Isaac Sim robot description), written by sphereguard export --format xrdf.\n";
  const std::string urdf = d.urdf_path.empty() ? std::string("URDF") : d.urdf_path;
  out += "# XRDF names no URDF; cuRobo takes it beside this file (which must end in .xrdf):\n";
  out += "#   v2:   KinematicsCfg.from_robot_yaml_file(\"THIS.xrdf\", urdf_path=\"" + urdf + "\")\n";
  out += "#   v0.7: CudaRobotModelConfig.from_robot_yaml_file(\"THIS.xrdf\", urdf_path=\"" + urdf + "\")\n";
  out += "format: xrdf\nformat_version: 1.0\n";
  out += "modifiers:\n  - set_base_frame: " + yamlString(d.base_link) + "\n";
  out += "default_joint_positions:" + std::string(d.default_joint_positions.empty() ? " {}" : "") + "\n";
  for (const auto& [joint, position] : d.default_joint_positions) out += "  " + yamlString(joint) + ": " + yamlFloat(position) + "\n";
  std::vector<std::string> names;
  std::vector<double> accelerations, jerks;
  for (const auto& j : d.cspace) {
    names.push_back(j.name);
    accelerations.push_back(j.acceleration_limit);
    jerks.push_back(j.jerk_limit);
  }
  out += "cspace:\n";
  out += "  joint_names: " + yamlList(names) + "\n";
  out += "  acceleration_limits: " + yamlFloatList(accelerations) + "\n";
  out += "  jerk_limits: " + yamlFloatList(jerks) + "\n";
  out += "tool_frames: " + yamlList(d.tool_frames) + "\n";
  const std::string group = yamlString(d.geometry_group);
  auto bufferMap = [&](const std::vector<std::pair<std::string, double>>& buffers) {
    std::string text = buffers.empty() ? " {}\n" : "\n";
    for (const auto& [link, value] : buffers) text += "    " + yamlString(link) + ": " + yamlFloat(value) + "\n";
    return text;
  };
  out += "collision:\n  geometry: " + group + "\n  buffer_distance:" + bufferMap(d.collision_buffer);
  out += "self_collision:\n  geometry: " + group + "\n  buffer_distance:" + bufferMap(d.self_collision_buffer);
  out += "  ignore:" + std::string(d.self_collision_ignore.empty() ? " {}" : "") + "\n";
  for (const auto& [link, others] : d.self_collision_ignore) out += "    " + yamlString(link) + ": " + yamlList(others) + "\n";
  out += "geometry:\n  " + group + ":\n    spheres:" + std::string(d.spheres.empty() ? " {}" : "") + "\n";
  for (const auto& link : d.spheres) {
    out += "      " + yamlString(link.link) + ":\n";
    for (const auto& sphere : link.spheres)
      out += "        - center: " + yamlVector(sphere.center) + "\n          radius: " + yamlFloat(sphere.radius) + "\n";
  }
  return out;
}

CuroboSpheres readXrdf(const std::filesystem::path& path) {
  const Source source{path.string()};
  const YAML::Node root = loadCuroboYaml(source, readFile(path));
  if (!root.IsMap()) fail(source, root.Mark(), "", "must be an XRDF (a map with format: xrdf)");
  // Lookups on const nodes only (yaml-cpp inserts keys through a mutable operator[]).
  const YAML::Node format = root["format"];
  if (!format.IsDefined() || !format.IsScalar() || format.Scalar() != "xrdf")
    fail(source, format.IsDefined() ? format.Mark() : root.Mark(), "format", "must be xrdf");
  const YAML::Node version = root["format_version"];
  if (!version.IsDefined()) fail(source, root.Mark(), "format_version", "missing (XRDF 1.0 writes format_version: 1.0)");
  const double version_number = curoboNumber(source, version, "format_version");
  if (version_number >= 2.0)
    fail(source, version.Mark(), "format_version", formatDouble(version_number) + " is not supported (this reader knows 1.x)");

  const YAML::Node geometry = root["geometry"];
  if (!geometry.IsDefined() || !geometry.IsMap() || geometry.size() == 0)
    fail(source, geometry.IsDefined() ? geometry.Mark() : root.Mark(), "geometry", "missing: an XRDF without a geometry group has no spheres");
  std::string group;
  const YAML::Node collision = root["collision"];
  if (collision.IsDefined()) {
    if (!collision.IsMap() || !collision["geometry"].IsDefined() || !collision["geometry"].IsScalar())
      fail(source, collision.Mark(), "collision.geometry", "missing: the name of the geometry group to use");
    group = collision["geometry"].Scalar();
  } else if (geometry.size() == 1) {
    group = geometry.begin()->first.Scalar();
  } else {
    fail(source, root.Mark(), "collision.geometry", "missing, and the file has " + std::to_string(geometry.size()) +
                                                        " geometry groups: which one holds the spheres?");
  }
  const YAML::Node chosen = geometry[group];
  if (!chosen.IsDefined()) fail(source, geometry.Mark(), "geometry." + group, "missing: collision.geometry names it");
  if (!chosen.IsMap() || !chosen["spheres"].IsDefined())
    fail(source, chosen.Mark(), "geometry." + group + ".spheres", "missing");
  CuroboSpheres out;
  readCuroboSphereMap(source, chosen["spheres"], "geometry." + group + ".spheres", out);
  const YAML::Node self = root["self_collision"];
  if (self.IsDefined() && self.IsMap() && self["ignore"].IsDefined())
    readCuroboIgnoreMap(source, self["ignore"], "self_collision.ignore", out);
  return out;
}

}  // namespace sg::config
