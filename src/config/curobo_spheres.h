#pragma once
// cuRobo's sphere format: robot_cfg.kinematics.collision_spheres, link → list of
// {center: [x, y, z], radius} in the link's frame (cuRobo's own robot configs, e.g.
// franka.yml). Export writes a file cuRobo (PyYAML) reads; import reads cuRobo's configs,
// lenient where cuRobo is (negative-radius placeholder spheres are skipped and reported).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/config/link_spheres.h"

namespace sg::config {

// A cuRobo spheres file: top-level collision_spheres (link → list of {center, radius}), the
// shape of cuRobo's content/configs/robot/spheres/*.yml that a robot config names with
// `collision_spheres: FILE`.
std::string toCuroboSpheresYaml(const std::vector<LinkSphereList>& links, const std::string& robot_name);

// The cuRobo loader a robot config is written for. The two accept disjoint key sets (an
// unknown key is a TypeError in both): v0.7 wants ee_link (+ link_names) and cspace
// retract_config; v2 wants tool_frames and cspace default_joint_position.
enum class CuroboVersion { V07, V2 };
CuroboVersion parseCuroboVersion(const std::string& text);  // "0.7" | "2"; throws sg::Error(Usage)

// What a complete cuRobo robot config says (robot_cfg.kinematics). Names are URDF links and
// joints; spheres are in each link's own frame.
struct CuroboRobotConfig {
  std::string robot_name;
  std::string urdf_path;                       // absolute: cuRobo joins relative paths to its own assets folder
  std::string asset_root_path;                 // absolute: the URDF's folder (meshes resolve against it)
  std::string base_link;                       // ancestor of every collision link and tool frame
  std::vector<std::string> tool_frames;        // v2 tool_frames; v0.7 ee_link = the first, link_names = all
  std::vector<LinkSphereList> spheres;         // collision_link_names and collision_spheres, in this order
  double collision_sphere_buffer = 0;          // [m] added to every sphere's radius
  std::vector<std::pair<std::string, double>> self_collision_buffer;  // link → [m]
  std::vector<std::pair<std::string, std::vector<std::string>>> self_collision_ignore;  // link → links
  std::vector<std::pair<std::string, double>> lock_joints;            // joint → position
  // cspace: the active joints then the locked ones (v2 wants exactly those), with positions.
  std::vector<std::string> joint_names;
  std::vector<double> default_joint_position;
  double max_acceleration = 15.0;              // cuRobo's scalar limits (its defaults in its configs)
  double max_jerk = 500.0;
};

// The robot config's YAML text (robot_cfg.kinematics), floats always written as floats
// (cuRobo checks isinstance(x, float): a YAML 0 is an int).
std::string toCuroboRobotConfigYaml(const CuroboRobotConfig& config, CuroboVersion version);

struct CuroboSpheres {
  std::vector<LinkSphereList> links;               // in file order
  std::vector<IgnoredPair> self_collision_ignore;  // reason "user"; names not checked here
  std::vector<std::string> warnings;               // placeholders skipped, odd entries
};

// Reads robot_cfg.kinematics.collision_spheres (or a top-level collision_spheres; a string
// there names a spheres file relative to this one, as cuRobo allows) and, when present,
// robot_cfg.kinematics.self_collision_ignore. Throws sg::Error(ControlYaml) with file, line
// and element for what cannot be read.
CuroboSpheres readCuroboSpheres(const std::filesystem::path& path);

}  // namespace sg::config
