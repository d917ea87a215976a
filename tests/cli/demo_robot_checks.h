#pragma once
// The demo-robot tests' own view of a URDF robot (urdfdom + Eigen, not the project's
// robot or kinematics code): link frames at given joint values, collision meshes read from
// the STL files, and which parts of an arm collide with the body or with itself.
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mesh_checks.h"

namespace sg::test {

using JointValues = std::map<std::string, double>;  // joint name -> value; absent joints at 0

// Parses `urdf_path` with urdfdom; fails the current test and returns null when it cannot.
urdf::ModelInterfaceSharedPtr parseUrdfFile(const std::filesystem::path& urdf_path);

// Frame of every link in the root link's frame.
std::map<std::string, Eigen::Isometry3d> linkFrames(const urdf::ModelInterface& model, const JointValues& q);

// SIDE_joint1 .. SIDE_joint7 (null entries for missing joints).
std::vector<urdf::JointConstSharedPtr> armJoints(const urdf::ModelInterface& model, const std::string& side);

// Collision mesh of each link that has one, in the link frame, read from the STL files
// next to `urdf_path`.
std::map<std::string, TriMesh> collisionMeshes(const urdf::ModelInterface& model, const std::filesystem::path& urdf_path);

// Rigid bodies of one arm: SIDE_linkK, and for K = 7 the gripper fixed to it.
std::vector<std::vector<std::string>> armBodies(const std::string& side);

// The given links' meshes, placed by `frames`, as one mesh.
TriMesh placedBody(const std::vector<std::string>& links, const std::map<std::string, TriMesh>& meshes,
                   const std::map<std::string, Eigen::Isometry3d>& frames);

// Collisions of one arm at `q`: its bodies 2..7 against torso, head and pedestal ("base"),
// and each body against the bodies of the same arm that are not its neighbours. Each as
// "linkA/linkB"; empty when there are none.
std::vector<std::string> armCollisions(const urdf::ModelInterface& model, const std::map<std::string, TriMesh>& meshes,
                                       const JointValues& q, const std::string& side);

Eigen::AlignedBox3d boundsOf(const TriMesh& mesh);
std::string joined(const std::vector<std::string>& items);

}  // namespace sg::test
