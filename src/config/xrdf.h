#pragma once
// XRDF, the robot description cuRobo and Isaac Sim read beside a URDF (format_version 1.0):
// the c-space with its limits and default positions, the tool frames, one sphere geometry
// group used for collision and self-collision, the buffers and the ignored pairs. It names
// no URDF; cuRobo is given the URDF with it. Where cuRobo's converter requires more than the
// Isaac ROS spec (default_joint_positions, tool_frames, self_collision.ignore, float literals,
// c-space in the URDF's joint order): docs/curobo.md.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sphereguard/config/curobo_spheres.h"
#include "sphereguard/config/link_spheres.h"

namespace sg::config {

struct XrdfCspaceJoint {
  std::string name;
  double acceleration_limit = 0;  // rad/s² or m/s²
  double jerk_limit = 0;          // rad/s³ or m/s³
};

struct XrdfDescription {
  std::string robot_name;
  std::string urdf_path;                      // for the header comment only: XRDF does not name its URDF
  std::string base_link;                      // modifiers: set_base_frame
  std::vector<XrdfCspaceJoint> cspace;        // the active joints, in the URDF file's joint order
  // Every actuated, non-mimic joint cuRobo's tree holds (active and locked), in file order:
  // cuRobo locks the joints that are not in the c-space at these positions.
  std::vector<std::pair<std::string, double>> default_joint_positions;
  std::vector<std::string> tool_frames;       // the first is the end effector
  std::string geometry_group;                 // the one group collision and self_collision name
  std::vector<LinkSphereList> spheres;        // URDF links, each in its own frame
  std::vector<std::pair<std::string, double>> collision_buffer;       // link → [m]
  std::vector<std::pair<std::string, double>> self_collision_buffer;  // link → [m]
  std::vector<std::pair<std::string, std::vector<std::string>>> self_collision_ignore;
};

std::string toXrdfYaml(const XrdfDescription& description);

// The spheres of an XRDF: the geometry group that `collision.geometry` names (or the only
// group when there is no collision section), and self_collision.ignore. Radius <= 0 is
// skipped and counted as for cuRobo's configs. Throws sg::Error(ControlYaml) naming the file,
// line and key for what cannot be read (not an XRDF, a missing group, malformed spheres).
CuroboSpheres readXrdf(const std::filesystem::path& path);

}  // namespace sg::config
