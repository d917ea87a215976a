#include "curobo_loader_emulation.h"

#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace sg::test {
namespace {

using Errors = std::vector<std::string>;

// PyYAML (YAML 1.1 + cuRobo's float resolver): what a plain scalar reads as.
bool isYamlInt(const YAML::Node& n) {
  return n.IsScalar() && std::regex_match(n.Scalar(), std::regex("[-+]?[0-9]+"));
}
bool isYamlFloat(const YAML::Node& n) {
  if (!n.IsScalar() || isYamlInt(n)) return false;
  return std::regex_match(n.Scalar(), std::regex(R"([-+]?([0-9]*\.[0-9]*|[0-9]+)([eE][-+]?[0-9]+)?)"));
}
bool isStringList(const YAML::Node& n) {
  if (!n.IsSequence()) return false;
  for (const auto& item : n)
    if (!item.IsScalar()) return false;
  return true;
}

const std::set<std::string> kKeys07 = {
    "base_link", "ee_link", "urdf_path", "asset_root_path", "link_names", "collision_link_names", "collision_spheres",
    "collision_sphere_buffer", "self_collision_buffer", "self_collision_ignore", "lock_joints", "extra_links",
    "extra_collision_spheres", "mesh_link_names", "cspace", "use_usd_kinematics", "usd_path", "usd_robot_root",
    "isaac_usd_path", "usd_flip_joints", "usd_flip_joint_limits", "external_asset_path", "external_robot_configs_path",
    "use_global_cumul", "compute_jacobian", "debug", "load_meshes", "add_object_link", "use_external_assets",
    "load_link_names_with_mesh"};
const std::set<std::string> kKeys2 = {
    "format_version", "base_link", "tool_frames", "urdf_path", "asset_root_path", "collision_link_names",
    "collision_spheres", "extra_collision_spheres", "collision_sphere_buffer", "self_collision_buffer",
    "self_collision_ignore", "lock_joints", "extra_links", "mesh_link_names", "grasp_contact_link_names",
    "load_tool_frames_with_mesh", "load_meshes", "use_global_cumul", "debug", "external_asset_path",
    "external_robot_configs_path", "num_envs", "load_collision_spheres", "cspace"};

}  // namespace

std::vector<std::string> curoboLoadErrors(const std::string& yaml_text, CuroboLoader loader) {
  Errors errors;
  const bool v2 = loader == CuroboLoader::V2;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return {"yaml: " + e.msg};
  }
  // RobotConfig.from_dict / RobotCfg.create: an optional robot_cfg wrapper, then kinematics.
  YAML::Node robot_cfg = root["robot_cfg"] ? root["robot_cfg"] : root;
  if (!robot_cfg.IsMap() || !robot_cfg["kinematics"] || !robot_cfg["kinematics"].IsMap())
    return {"KeyError: 'kinematics'"};
  for (const auto& entry : robot_cfg) {
    const std::string key = entry.first.Scalar();
    if (key != "kinematics" && !(v2 && key == "load_dynamics"))
      errors.push_back("TypeError: RobotConfig got an unexpected keyword argument '" + key + "'");
  }
  const YAML::Node k = robot_cfg["kinematics"];
  for (const auto& entry : k) {
    const std::string key = entry.first.Scalar();
    if (!(v2 ? kKeys2 : kKeys07).count(key))
      errors.push_back("TypeError: unexpected keyword argument '" + key + "'");
  }
  if (!k["base_link"] || !k["base_link"].IsScalar()) errors.push_back("TypeError: missing base_link");
  std::vector<std::string> frames;  // the links cuRobo builds chains to
  if (v2) {
    if (!k["tool_frames"] || k["tool_frames"].IsNull()) errors.push_back("ValueError: tool_frames must be specified");
    else if (!isStringList(k["tool_frames"])) errors.push_back("tool_frames must be a list of link names");
    else for (const auto& f : k["tool_frames"]) frames.push_back(f.Scalar());
  } else {
    if (!k["ee_link"] || !k["ee_link"].IsScalar()) errors.push_back("TypeError: missing ee_link");
    else frames.push_back(k["ee_link"].Scalar());
    if (k["link_names"] && !k["link_names"].IsNull()) {
      if (!isStringList(k["link_names"])) errors.push_back("link_names must be a list");
      else for (const auto& f : k["link_names"]) frames.push_back(f.Scalar());
    }
  }
  // urdf_path: join_path(get_assets_path(), urdf_path): only an absolute path leaves cuRobo's assets.
  urdf::ModelInterfaceSharedPtr model;
  if (!k["urdf_path"] || !k["urdf_path"].IsScalar()) {
    errors.push_back("urdf_path missing: UrdfKinematicsParser(None)");
  } else {
    const std::filesystem::path urdf = k["urdf_path"].Scalar();
    if (!urdf.is_absolute()) errors.push_back("urdf_path " + urdf.string() + " is relative: cuRobo looks under its assets folder");
    std::ifstream in(urdf);
    std::stringstream text;
    text << in.rdbuf();
    if (!in) errors.push_back("urdf_path " + urdf.string() + " cannot be read");
    else if (!(model = urdf::parseURDF(text.str()))) errors.push_back("urdf_path " + urdf.string() + " does not parse");
  }

  // Spheres and the keys that must then be dicts.
  std::vector<std::string> collision_links;
  if (k["collision_link_names"] && !k["collision_link_names"].IsNull()) {
    if (!isStringList(k["collision_link_names"])) errors.push_back("collision_link_names must be a list");
    else for (const auto& l : k["collision_link_names"]) collision_links.push_back(l.Scalar());
  }
  const YAML::Node spheres = k["collision_spheres"];
  if (!collision_links.empty()) {
    if (!spheres || spheres.IsNull()) {
      errors.push_back("ValueError: collision link names are provided without robot collision spheres");
    } else if (spheres.IsScalar()) {
      errors.push_back("collision_spheres names a file under cuRobo's configs folder: " + spheres.Scalar());
    } else if (!spheres.IsMap()) {
      errors.push_back("collision_spheres must be a dict");
    } else {
      for (const auto& link : collision_links)
        if (!spheres[link]) errors.push_back("KeyError: '" + link + "' (collision link without spheres)");
      for (const auto& entry : spheres) {
        const std::string link = entry.first.Scalar();
        if (!entry.second.IsSequence()) {
          errors.push_back("collision_spheres." + link + " must be a list");
          continue;
        }
        for (const auto& sphere : entry.second) {
          if (!sphere.IsMap() || !sphere["center"] || !sphere["radius"]) {
            errors.push_back("KeyError: 'center'/'radius' in collision_spheres." + link);
            continue;
          }
          const YAML::Node c = sphere["center"];
          if (!c.IsSequence() || c.size() != 3) errors.push_back("collision_spheres." + link + ": center needs 3 numbers");
          else for (const auto& x : c) if (!isYamlFloat(x) && !isYamlInt(x)) errors.push_back("collision_spheres." + link + ": center not numeric");
          if (!isYamlFloat(sphere["radius"]) && !isYamlInt(sphere["radius"])) errors.push_back("collision_spheres." + link + ": radius not numeric");
        }
      }
    }
    for (const char* key : {"self_collision_buffer", "self_collision_ignore"})
      if (!k[key] || !k[key].IsMap())
        errors.push_back(std::string("AttributeError: 'NoneType' object has no attribute (") + key + " must be a dict)");
  }
  if (k["collision_sphere_buffer"]) {
    const YAML::Node b = k["collision_sphere_buffer"];
    if (b.IsMap()) {
      for (const auto& entry : b) if (!isYamlFloat(entry.second)) errors.push_back("collision_sphere_buffer values must be floats");
    } else if (!isYamlFloat(b)) {
      errors.push_back("TypeError: collision_sphere_buffer " + (b.IsScalar() ? b.Scalar() : std::string("?")) +
                       " is not a float (isinstance check)");
    }
  }
  if (k["self_collision_buffer"] && k["self_collision_buffer"].IsMap())
    for (const auto& entry : k["self_collision_buffer"])
      if (!isYamlFloat(entry.second) && !isYamlInt(entry.second)) errors.push_back("self_collision_buffer values must be numbers");
  if (k["self_collision_ignore"] && k["self_collision_ignore"].IsMap())
    for (const auto& entry : k["self_collision_ignore"])
      if (!entry.second.IsNull() && !isStringList(entry.second)) errors.push_back("self_collision_ignore values must be lists");

  if (!model) return errors;
  // The tree: chains from base_link to every frame and collision link (get_chain).
  const std::string base = k["base_link"] && k["base_link"].IsScalar() ? k["base_link"].Scalar() : "";
  std::set<std::string> active, mimic, all_joints;
  for (const auto& [name, joint] : model->joints_) {
    all_joints.insert(name);
    if (joint->mimic) mimic.insert(name);
  }
  std::vector<std::string> targets = frames;
  targets.insert(targets.end(), collision_links.begin(), collision_links.end());
  std::set<std::string> tree_joints;
  for (const auto& target : targets) {
    auto link = model->getLink(target);
    if (!link) {
      errors.push_back("KeyError: '" + target + "' (not a URDF link)");
      continue;
    }
    std::vector<std::string> joints;
    while (link && link->name != base) {
      if (!link->parent_joint) break;
      joints.push_back(link->parent_joint->name);
      link = model->getLink(link->parent_joint->parent_link_name);
    }
    if (!link || link->name != base) {
      errors.push_back("Link " + target + " not found in parent map (not below base_link " + base + ")");
      continue;
    }
    for (const auto& j : joints) {
      const auto joint = model->getJoint(j);
      if (joint->type != urdf::Joint::FIXED && joint->type != urdf::Joint::FLOATING && joint->type != urdf::Joint::PLANAR)
        tree_joints.insert(j);
    }
  }
  // v2 tolerates a locked joint outside the tree when the c-space lists it (kinematics_loader
  // _get_validated_cspace_lock_joints: "cspace lock joints"), which is what its XRDF
  // converter writes for every actuated joint it does not drive.
  std::set<std::string> cspace_names;
  if (k["cspace"] && k["cspace"].IsMap() && isStringList(k["cspace"]["joint_names"]))
    for (const auto& n : k["cspace"]["joint_names"]) cspace_names.insert(n.Scalar());
  std::set<std::string> locked;
  if (k["lock_joints"] && !k["lock_joints"].IsNull()) {
    if (!k["lock_joints"].IsMap()) {
      errors.push_back("lock_joints must be a dict");
    } else {
      for (const auto& entry : k["lock_joints"]) {
        const std::string j = entry.first.Scalar();
        locked.insert(j);
        const bool tolerated = v2 && cspace_names.count(j) && all_joints.count(j) &&
                               model->getJoint(j)->type != urdf::Joint::FIXED;
        if (!tree_joints.count(j) && !tolerated)
          errors.push_back("KeyError/ValueError: lock joint " + j + " is not in the kinematic tree");
        if (v2 && mimic.count(j)) errors.push_back("ValueError: lock_joints contains mimic joint names (" + j + ")");
        if (!isYamlFloat(entry.second) && !isYamlInt(entry.second)) errors.push_back("lock_joints values must be numbers");
      }
    }
  }
  for (const auto& j : tree_joints)
    if (!locked.count(j) && !mimic.count(j)) active.insert(j);

  if (k["cspace"] && !k["cspace"].IsNull()) {
    const YAML::Node cs = k["cspace"];
    const std::set<std::string> allowed = v2 ? std::set<std::string>{"joint_names", "default_joint_position", "null_space_weight",
                                                                      "cspace_distance_weight", "null_space_maximum_distance",
                                                                      "max_acceleration", "max_jerk", "velocity_scale",
                                                                      "acceleration_scale", "jerk_scale", "position_limit_clip"}
                                             : std::set<std::string>{"joint_names", "retract_config", "null_space_weight",
                                                                      "cspace_distance_weight", "max_acceleration", "max_jerk",
                                                                      "velocity_scale", "acceleration_scale", "jerk_scale",
                                                                      "position_limit_clip"};
    for (const auto& entry : cs)
      if (!allowed.count(entry.first.Scalar())) errors.push_back("TypeError: cspace got an unexpected keyword '" + entry.first.Scalar() + "'");
    if (!cs["joint_names"] || !isStringList(cs["joint_names"])) {
      errors.push_back("TypeError: cspace needs joint_names");
      return errors;
    }
    std::vector<std::string> names;
    for (const auto& n : cs["joint_names"]) names.push_back(n.Scalar());
    const std::set<std::string> name_set(names.begin(), names.end());
    if (name_set.size() != names.size()) errors.push_back("ValueError: cspace contains duplicate joint names");
    for (const auto& j : active)
      if (!name_set.count(j)) errors.push_back("ValueError: cspace is missing active tree joint " + j);
    if (v2)
      for (const auto& j : names)
        if (!active.count(j) && !locked.count(j))
          errors.push_back("ValueError: cspace joint " + j + " is neither active in the tree nor locked");
    const char* position_key = v2 ? "default_joint_position" : "retract_config";
    size_t length = names.size();
    if (cs[position_key]) {
      if (!cs[position_key].IsSequence()) errors.push_back(std::string(position_key) + " must be a list");
      else length = cs[position_key].size();
      if (length != names.size()) errors.push_back(std::string(position_key) + " length differs from joint_names");
    }
    for (const char* key : {"null_space_weight", "cspace_distance_weight"})
      if (cs[key] && (!cs[key].IsSequence() || cs[key].size() != length))
        errors.push_back(std::string("ValueError: ") + key + " length does not match");
    for (const char* key : {"max_acceleration", "max_jerk"})
      if (cs[key] && !cs[key].IsSequence() && !isYamlFloat(cs[key]))
        errors.push_back(std::string("'int' object is not subscriptable: cspace.") + key + " must be a float");
  }
  return errors;
}

}  // namespace sg::test
