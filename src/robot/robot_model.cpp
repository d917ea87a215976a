#include "sphereguard/robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

#include "sphereguard/common/error.h"
#include "sphereguard/robot/mesh_loader.h"
#include "sphereguard/robot/package_resolver.h"
#include "sphereguard/robot/primitive_mesh.h"
#include "sphereguard/robot/urdf_reader.h"

namespace sg::robot {

namespace fs = std::filesystem;

const char* geometryKindName(GeometryKind kind) { return kind == GeometryKind::Collision ? "collision" : "visual"; }

GeometryKind parseGeometryKind(const std::string& name) {
  if (name == "collision") return GeometryKind::Collision;
  if (name == "visual") return GeometryKind::Visual;
  throw Error(ErrorKind::Usage, "--geometry", name, "must be 'collision' or 'visual'");
}

namespace {

std::string inQuotes(const std::string& name) { return "'" + name + "'"; }

// Scale in the element frame, then the element origin: the element's mesh in link frame.
Mesh placeElementMesh(const Mesh& raw, const Eigen::Vector3d& scale, const Eigen::Isometry3d& origin) {
  Mesh placed;
  placed.vertices.reserve(raw.vertices.size());
  for (const auto& v : raw.vertices) placed.vertices.push_back(origin * v.cwiseProduct(scale));
  placed.triangles = raw.triangles;
  // A negative scale along an odd number of axes mirrors the mesh; keep it outward-facing.
  if (scale.prod() < 0)
    for (auto& t : placed.triangles) std::swap(t[1], t[2]);
  return placed;
}

void loadElements(LinkGeometry& geometry, const std::string& link_name, const char* kind_name, const std::string& urdf_file,
                  const fs::path& urdf_dir, const LoadOptions& options, std::map<fs::path, MeshReadResult>& cache) {
  for (size_t i = 0; i < geometry.elements.size(); ++i) {
    GeometryElement& element = geometry.elements[i];
    if (!element.error.empty()) continue;  // the reader found it broken
    const std::string prefix =
        urdf_file + ": link " + inQuotes(link_name) + " " + kind_name + "[" + std::to_string(i) + "]: ";
    Mesh raw;
    switch (element.shape) {
      case GeometryElement::Shape::Mesh: {
        const ResolvedUri resolved = resolveMeshUri(element.uri, urdf_dir, options.package_dirs);
        if (!resolved.error.empty()) {
          element.error = prefix + resolved.error;
          continue;
        }
        element.source = resolved.path.string();
        if (!options.load_meshes) continue;
        auto it = cache.find(resolved.path);
        if (it == cache.end()) it = cache.emplace(resolved.path, readMeshFile(resolved.path)).first;
        if (!it->second.problem.empty()) {
          element.error = prefix + "mesh file " + element.source + " " + it->second.problem;
          continue;
        }
        if (!element.scale.allFinite() || element.scale.cwiseAbs().minCoeff() == 0) {
          element.error = prefix + "mesh scale must be finite and non-zero";
          continue;
        }
        raw = it->second.mesh;
        break;
      }
      case GeometryElement::Shape::Box:
        if (!(element.box_size.minCoeff() > 0) || !element.box_size.allFinite()) {
          element.error = prefix + "box size must be positive";
          continue;
        }
        raw = boxMesh(element.box_size);
        break;
      case GeometryElement::Shape::Cylinder:
        if (!(element.radius > 0 && element.length > 0) || !std::isfinite(element.radius) || !std::isfinite(element.length)) {
          element.error = prefix + "cylinder radius and length must be positive";
          continue;
        }
        raw = cylinderMesh(element.radius, element.length);
        break;
      case GeometryElement::Shape::Sphere:
        if (!(element.radius > 0) || !std::isfinite(element.radius)) {
          element.error = prefix + "sphere radius must be positive";
          continue;
        }
        raw = sphereMesh(element.radius);
        break;
    }
    element.mesh = placeElementMesh(raw, element.shape == GeometryElement::Shape::Mesh ? element.scale : Eigen::Vector3d::Ones(),
                                    element.origin);
    geometry.merged.append(element.mesh, Eigen::Isometry3d::Identity());
  }
}

kin::JointType toChainJointType(JointKind kind) {
  switch (kind) {
    case JointKind::Continuous: return kin::JointType::Continuous;
    case JointKind::Prismatic: return kin::JointType::Prismatic;
    default: return kin::JointType::Revolute;
  }
}

}  // namespace

RobotModel RobotModel::load(const fs::path& urdf, const LoadOptions& options) {
  UrdfDescription description = readUrdf(urdf);
  RobotModel model;
  model.name_ = description.robot_name;
  model.urdf_path_ = urdf;
  model.root_link_ = description.root_link;
  model.links_ = std::move(description.links);
  model.joints_ = std::move(description.joints);
  for (size_t i = 0; i < model.links_.size(); ++i) model.link_index_[model.links_[i].name] = i;
  for (size_t i = 0; i < model.joints_.size(); ++i) model.joint_index_[model.joints_[i].name] = i;

  std::error_code ec;
  const fs::path urdf_dir = fs::absolute(urdf, ec).parent_path();
  // Baxter's two arms use the same files: read each once.
  std::map<fs::path, MeshReadResult> cache;
  for (Link& link : model.links_) {
    loadElements(link.collision, link.name, "collision", urdf.string(), urdf_dir, options, cache);
    loadElements(link.visual, link.name, "visual", urdf.string(), urdf_dir, options, cache);
  }
  return model;
}

const Link* RobotModel::findLink(const std::string& name) const {
  auto it = link_index_.find(name);
  return it == link_index_.end() ? nullptr : &links_[it->second];
}

const Joint* RobotModel::findJoint(const std::string& name) const {
  auto it = joint_index_.find(name);
  return it == joint_index_.end() ? nullptr : &joints_[it->second];
}

const Link& RobotModel::link(const std::string& name) const {
  if (const Link* l = findLink(name)) return *l;
  throw Error(ErrorKind::Arm, urdf_path_.string(), "link " + inQuotes(name), "no such link in the URDF");
}

std::pair<std::string, Eigen::Isometry3d> RobotModel::movingAncestor(const std::string& link_name) const {
  Eigen::Isometry3d ancestor_to_link = Eigen::Isometry3d::Identity();
  const Link* current = &link(link_name);
  // Floating and planar joints (JointKind::Other) are not fixed either: they end the body.
  while (!current->parent_joint.empty()) {
    const Joint& joint = *findJoint(current->parent_joint);
    if (joint.kind != JointKind::Fixed) break;
    ancestor_to_link = joint.origin * ancestor_to_link;
    current = &link(joint.parent_link);
  }
  return {current->name, ancestor_to_link};
}

Eigen::Isometry3d RobotModel::zeroPose(const std::string& link_name) const {
  Eigen::Isometry3d root_to_link = Eigen::Isometry3d::Identity();
  for (const Link* current = &link(link_name); !current->parent_joint.empty();) {
    const Joint& joint = *findJoint(current->parent_joint);
    root_to_link = joint.origin * root_to_link;
    current = &link(joint.parent_link);
  }
  return root_to_link;
}

std::vector<std::string> RobotModel::rigidBodyLinks(const std::string& link_name) const {
  std::vector<std::string> body;
  std::function<void(const Link&)> visit = [&](const Link& l) {
    body.push_back(l.name);
    for (const auto& joint_name : l.child_joints) {
      const Joint& joint = *findJoint(joint_name);
      if (joint.kind == JointKind::Fixed) visit(link(joint.child_link));
    }
  };
  visit(link(link_name));
  return body;
}

Mesh RobotModel::rigidBodyMesh(const std::string& link_name, GeometryKind kind) const {
  Mesh mesh;
  std::function<void(const Link&, const Eigen::Isometry3d&)> visit = [&](const Link& l, const Eigen::Isometry3d& body_to_link) {
    mesh.append(l.geometry(kind).merged, body_to_link);
    for (const auto& joint_name : l.child_joints) {
      const Joint& joint = *findJoint(joint_name);
      if (joint.kind == JointKind::Fixed) visit(link(joint.child_link), body_to_link * joint.origin);
    }
  };
  visit(link(link_name), Eigen::Isometry3d::Identity());
  return mesh;
}

kin::Chain RobotModel::chain(const std::string& base_link, const std::string& tip_link, const std::string& tool_frame) const {
  const std::string file = urdf_path_.string();
  if (!findLink(base_link)) throw Error(ErrorKind::Arm, file, "base link " + inQuotes(base_link), "no such link in the URDF");
  if (!findLink(tip_link)) throw Error(ErrorKind::Arm, file, "tip link " + inQuotes(tip_link), "no such link in the URDF");

  // Joints from the tip up to the base, then reversed.
  std::vector<const Joint*> path;
  for (const Link* current = &link(tip_link); current->name != base_link;) {
    if (current->parent_joint.empty())
      throw Error(ErrorKind::Arm, file, "tip link " + inQuotes(tip_link),
                  "does not descend from base link " + inQuotes(base_link));
    const Joint* joint = findJoint(current->parent_joint);
    path.push_back(joint);
    current = &link(joint->parent_link);
  }
  std::reverse(path.begin(), path.end());

  std::vector<kin::ChainJoint> joints;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed joints since the last movable one
  for (const Joint* joint : path) {
    if (joint->kind == JointKind::Fixed) {
      pending = pending * joint->origin;
      continue;
    }
    if (!joint->movable())
      throw Error(ErrorKind::Arm, file, "joint " + inQuotes(joint->name),
                  "is floating or planar: an arm chain takes revolute, continuous, prismatic and fixed joints only");
    kin::ChainJoint cj;
    cj.name = joint->name;
    cj.type = toChainJointType(joint->kind);
    cj.origin = pending * joint->origin;
    cj.axis = joint->axis;
    cj.lower = joint->lower;
    cj.upper = joint->upper;
    cj.max_velocity = joint->max_velocity;
    cj.link = joint->child_link;
    joints.push_back(std::move(cj));
    pending = Eigen::Isometry3d::Identity();
  }
  if (joints.empty())
    throw Error(ErrorKind::Arm, file, "arm " + inQuotes(base_link) + " → " + inQuotes(tip_link), "has no movable joint");

  Eigen::Isometry3d tip_offset = pending;
  if (!tool_frame.empty()) {
    if (!findLink(tool_frame)) throw Error(ErrorKind::Arm, file, "tool frame " + inQuotes(tool_frame), "no such link in the URDF");
    auto [ancestor, ancestor_to_tool] = movingAncestor(tool_frame);
    if (ancestor != joints.back().link)
      throw Error(ErrorKind::Arm, file, "tool frame " + inQuotes(tool_frame),
                  "is not rigidly attached to the arm's last moving link " + inQuotes(joints.back().link) + " (it moves with " +
                      inQuotes(ancestor) + ")");
    tip_offset = ancestor_to_tool;
  }
  return kin::Chain(base_link, zeroPose(base_link), std::move(joints), tip_link, tip_offset);
}

std::vector<ArmProposal> RobotModel::proposeArms(int min_joints) const {
  // Gripper fingers are prismatic joints with nothing movable after them: not arm joints.
  std::map<std::string, bool> has_arm_joint_below;  // link → some arm joint in its subtree
  auto isArmJoint = [&](const Joint& joint) {
    if (!joint.movable()) return false;
    if (joint.kind != JointKind::Prismatic) return true;
    return has_arm_joint_below[joint.child_link];
  };
  for (auto it = links_.rbegin(); it != links_.rend(); ++it) {  // children before parents
    bool below = false;
    for (const auto& joint_name : it->child_joints) {
      const Joint& joint = *findJoint(joint_name);
      below = below || isArmJoint(joint) || has_arm_joint_below[joint.child_link];
    }
    has_arm_joint_below[it->name] = below;
  }
  // Number of subtrees of a link that hold arm joints: >= 2 makes it a branch point.
  auto armBranches = [&](const Link& l) {
    int branches = 0;
    for (const auto& joint_name : l.child_joints) {
      const Joint& joint = *findJoint(joint_name);
      if (isArmJoint(joint) || has_arm_joint_below[joint.child_link]) ++branches;
    }
    return branches;
  };

  std::vector<ArmProposal> proposals;
  for (const Link& l : links_) {
    if (l.parent_joint.empty() || !isArmJoint(*findJoint(l.parent_joint)) || has_arm_joint_below[l.name]) continue;
    // `l` ends a branch of arm joints: walk up to the branch point or the root.
    int count = 0;
    std::string first_joint_parent;
    for (const Link* current = &l; !current->parent_joint.empty();) {
      const Joint& joint = *findJoint(current->parent_joint);
      const Link& parent = link(joint.parent_link);
      if (isArmJoint(joint)) {
        ++count;
        first_joint_parent = parent.name;
      }
      if (armBranches(parent) >= 2) break;
      current = &parent;
    }
    if (count >= min_joints) proposals.push_back({first_joint_parent, l.name, count});
  }
  return proposals;
}

}  // namespace sg::robot
