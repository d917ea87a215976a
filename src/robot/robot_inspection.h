#pragma once
// What `sphereguard inspect` reports about a robot, as data (tests check it) and as text
// (the command prints it): the kinematic tree, the arms (from a config or proposed), and
// per link its geometry — sources, triangles, whether closed, volume, bounds — plus every
// element that could not be loaded.
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/robot/mesh_topology.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::robot {

struct LinkGeometrySummary {
  std::string link;
  std::vector<std::string> sources;  // one per loaded element (mesh path or primitive description)
  int elements = 0;                  // elements in the URDF, loaded or not
  int triangles = 0;
  MeshTopology topology;             // of the merged geometry
  Eigen::AlignedBox3d bounds;        // link frame
  // For an open surface, what fit will do with it ("holes filled (1)", "convex hull: ...").
  // The robot layer has no geometry library; the caller fills it (inspect does).
  std::string solid_note;
};

struct ArmSummary {
  ArmSpec spec;
  int dof = 0;
  std::vector<std::string> joints;
  std::string evidence;  // proposed arms: why this name (arm_naming.h)
};

struct RobotInspection {
  GeometryKind geometry = GeometryKind::Collision;
  bool arms_proposed = false;          // true when no config named them
  std::vector<ArmSummary> arms;
  std::vector<LinkGeometrySummary> links;  // links that have elements of `geometry`, tree order
  std::vector<std::string> errors;         // elements that could not be loaded (both kinds)
  int total_triangles = 0;
};

// Arms from `config` when given (checked against the model), else proposeNamedArms().
RobotInspection inspectRobot(const RobotModel& model, GeometryKind geometry, const RobotConfig* config = nullptr);

std::string formatKinematicTree(const RobotModel& model);
std::string formatInspection(const RobotModel& model, const RobotInspection& inspection);

}  // namespace sg::robot
