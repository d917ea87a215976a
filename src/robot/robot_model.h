#pragma once
// A robot read from URDF: its kinematic tree, each link's geometry (collision and visual,
// loaded from meshes and primitives into the link frame) and the serial chains of its arms.
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/kinematics/chain.h"
#include "sphereguard/robot/mesh.h"

namespace sg::robot {

enum class GeometryKind { Collision, Visual };
const char* geometryKindName(GeometryKind kind);
GeometryKind parseGeometryKind(const std::string& name);  // "collision" | "visual", throws Usage

enum class JointKind { Revolute, Continuous, Prismatic, Fixed, Other };

struct Joint {
  std::string name;
  JointKind kind = JointKind::Fixed;
  std::string parent_link;
  std::string child_link;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent link frame → joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double lower = 0, upper = 0, max_velocity = 0, max_effort = 0;
  std::string mimic;  // <mimic joint="..."/>: the joint this one follows ("" = none)
  int file_order = 0; // position among the file's <joint> elements (joints() is in tree order);
                      // cuRobo's XRDF reader pairs values by this order
  bool movable() const { return kind == JointKind::Revolute || kind == JointKind::Continuous || kind == JointKind::Prismatic; }
};

// One <collision> or <visual> element of a link.
struct GeometryElement {
  enum class Shape { Mesh, Box, Cylinder, Sphere };
  Shape shape = Shape::Mesh;
  std::string source;            // mesh: resolved absolute path; primitive: e.g. "cylinder r=0.05 l=0.3"
  std::string uri;               // mesh filename as written in the URDF
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // link frame → element frame
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  double radius = 0, length = 0;
  Mesh mesh;                     // in the link frame (origin and scale applied); empty if it failed
  std::string error;             // why it could not be loaded ("" when loaded)
};

struct LinkGeometry {
  std::vector<GeometryElement> elements;
  Mesh merged;                   // all loaded elements, in the link frame
};

struct Link {
  std::string name;
  std::string parent_joint;               // "" for the root
  std::vector<std::string> child_joints;
  LinkGeometry collision;
  LinkGeometry visual;
  const LinkGeometry& geometry(GeometryKind kind) const { return kind == GeometryKind::Collision ? collision : visual; }
};

struct LoadOptions {
  std::map<std::string, std::filesystem::path> package_dirs;  // --package-dir PKG=DIR
  bool load_meshes = true;
};

// A proposed arm: a chain from base to tip with at least 6 movable joints.
struct ArmProposal {
  std::string base_link;
  std::string tip_link;
  int movable_joints = 0;
};

class RobotModel {
 public:
  // Throws sg::Error(Urdf) for malformed URDF; mesh problems are recorded per element
  // (GeometryElement::error), so one missing mesh does not hide the rest.
  static RobotModel load(const std::filesystem::path& urdf, const LoadOptions& options = {});

  const std::string& name() const { return name_; }
  const std::filesystem::path& urdfPath() const { return urdf_path_; }
  const std::string& rootLink() const { return root_link_; }
  const std::vector<Link>& links() const { return links_; }      // in tree order (parents first)
  const std::vector<Joint>& joints() const { return joints_; }
  const Link* findLink(const std::string& name) const;           // nullptr when absent
  const Joint* findJoint(const std::string& name) const;
  const Link& link(const std::string& name) const;               // throws sg::Error(Arm) when absent

  // The nearest ancestor of `link` (itself included) whose parent joint is movable, or the
  // root; and the fixed transform from that ancestor's frame to `link`'s frame.
  std::pair<std::string, Eigen::Isometry3d> movingAncestor(const std::string& link) const;
  // Fixed transform root → link at the zero configuration (all movable joints at 0).
  Eigen::Isometry3d zeroPose(const std::string& link) const;

  // The rigid body that moves with `link`: its own geometry and that of every link attached
  // to it by fixed joints (recursively), in `link`'s frame. Baxter hangs part of each arm
  // on fixed helper links (`*_upper_elbow_visual`), which this merges in.
  Mesh rigidBodyMesh(const std::string& link, GeometryKind kind) const;
  // The links whose geometry rigidBodyMesh(link) merges (link itself first).
  std::vector<std::string> rigidBodyLinks(const std::string& link) const;

  // Serial chain from base_link to tip_link (tip must descend from base). Fixed joints are
  // folded into the next movable joint's origin; `tool_frame` (a link fixed to the tip,
  // optional) sets the tool offset. Throws sg::Error(Arm) naming the link when impossible.
  kin::Chain chain(const std::string& base_link, const std::string& tip_link,
                   const std::string& tool_frame = "") const;

  // Two (or more) disjoint chains of >= min_joints movable joints, as `inspect` proposes.
  std::vector<ArmProposal> proposeArms(int min_joints = 6) const;

 private:
  std::string name_;
  std::filesystem::path urdf_path_;
  std::string root_link_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::map<std::string, size_t> link_index_;
  std::map<std::string, size_t> joint_index_;
};

}  // namespace sg::robot
