#include "sphereguard/model/curobo_export.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "sphereguard/common/error.h"
#include "sphereguard/config/link_spheres.h"

namespace sg::model {
namespace {

// Distance from p to the box (0 inside) and squared distance to the nearest vertex, for
// ranking candidates; a mesh that did not load ranks last.
std::pair<double, double> distanceTo(const robot::Mesh& mesh, const Eigen::Vector3d& p) {
  if (mesh.empty()) return {std::numeric_limits<double>::infinity(), 0};
  const Eigen::AlignedBox3d box = mesh.bounds();
  const double to_box = (p - p.cwiseMax(box.min()).cwiseMin(box.max())).norm();
  double to_vertex = std::numeric_limits<double>::infinity();
  for (const auto& v : mesh.vertices) to_vertex = std::min(to_vertex, (v - p).squaredNorm());
  return {to_box, to_vertex};
}

// Links from the root down to `link` (root first).
std::vector<std::string> pathFromRoot(const robot::RobotModel& robot, const std::string& link) {
  std::vector<std::string> path;
  for (const robot::Link* l = &robot.link(link);;) {
    path.push_back(l->name);
    if (l->parent_joint.empty()) break;
    l = &robot.link(robot.findJoint(l->parent_joint)->parent_link);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

std::vector<std::string> bodyLinksWithGeometry(const robot::RobotModel& robot, const std::string& body_link,
                                               robot::GeometryKind kind) {
  if (robot.findLink(body_link) == nullptr)
    throw Error(ErrorKind::Urdf, robot.urdfPath().string(), body_link, "the spheres name a link this URDF does not have");
  std::vector<std::string> links;
  for (const auto& name : robot.rigidBodyLinks(body_link))
    if (!robot.link(name).geometry(kind).elements.empty()) links.push_back(name);
  return links;
}

std::vector<config::LinkSphereList> spheresOnUrdfLinks(const robot::RobotModel& robot, const config::ControlDocument& model) {
  std::vector<config::LinkSphereList> out;
  auto listFor = [&out](const std::string& link) -> config::LinkSphereList& {
    for (auto& list : out)
      if (list.link == link) return list;
    out.push_back({link, {}});
    return out.back();
  };
  const robot::GeometryKind kind = robot::parseGeometryKind(model.geometry);
  for (const auto& body : config::spheresPerLink(model)) {
    const std::vector<std::string> candidates = bodyLinksWithGeometry(robot, body.link, kind);
    if (candidates.size() <= 1) {
      // One link carries the body's geometry (itself, or one fixed child when the body link is bare).
      const std::string owner = candidates.empty() ? body.link : candidates.front();
      const Eigen::Isometry3d to_owner = robot.zeroPose(owner).inverse() * robot.zeroPose(body.link);
      for (const auto& sphere : body.spheres) listFor(owner).spheres.push_back({to_owner * sphere.center, sphere.radius});
      continue;
    }
    for (const auto& sphere : body.spheres) {
      std::string best;
      std::pair<double, double> best_distance{std::numeric_limits<double>::infinity(), 0};
      Eigen::Vector3d best_center = sphere.center;
      for (const auto& name : candidates) {
        const Eigen::Vector3d center = robot.zeroPose(name).inverse() * robot.zeroPose(body.link) * sphere.center;
        const auto distance = distanceTo(robot.link(name).geometry(kind).merged, center);
        if (distance < best_distance) {
          best_distance = distance;
          best = name;
          best_center = center;
        }
      }
      listFor(best).spheres.push_back({best_center, sphere.radius});
    }
  }
  return out;
}

config::CuroboRobotConfig curoboRobotConfig(const robot::RobotModel& robot, const config::ControlDocument& model) {
  config::CuroboRobotConfig c;
  c.robot_name = model.robot_name;
  c.urdf_path = std::filesystem::absolute(robot.urdfPath()).lexically_normal().string();
  c.asset_root_path = std::filesystem::path(c.urdf_path).parent_path().string();
  c.spheres = spheresOnUrdfLinks(robot, model);
  for (const auto& arm : model.arms) c.tool_frames.push_back(arm.tool_frame.empty() ? arm.chain.tipLink() : arm.tool_frame);

  // base_link: the deepest link on every path from the root to a collision link or tool frame.
  std::vector<std::string> targets = c.tool_frames;
  for (const auto& list : c.spheres) targets.push_back(list.link);
  std::vector<std::vector<std::string>> paths;
  for (const auto& target : targets) paths.push_back(pathFromRoot(robot, target));
  std::vector<std::string> common = paths.front();
  for (const auto& path : paths) {
    size_t k = 0;
    while (k < common.size() && k < path.size() && common[k] == path[k]) ++k;
    common.resize(k);
  }
  if (common.empty()) throw Error(ErrorKind::Internal, "curobo export", model.robot_name, "no common base link");
  c.base_link = common.back();

  // The joints cuRobo's tree holds: those on the paths from base_link to every target.
  std::set<std::string> arm_joints;
  for (const auto& arm : model.arms)
    for (const auto& joint : arm.chain.joints()) {
      arm_joints.insert(joint.name);
      c.joint_names.push_back(joint.name);
      c.default_joint_position.push_back(std::clamp(0.0, joint.lower, joint.upper));
    }
  std::vector<std::string> locked;
  for (const auto& path : paths) {
    for (size_t k = common.size(); k < path.size(); ++k) {
      const robot::Joint& joint = *robot.findJoint(robot.link(path[k]).parent_joint);
      // A mimic joint follows its leader: cuRobo refuses it in lock_joints and cspace.
      if (joint.movable() && joint.mimic.empty() && !arm_joints.count(joint.name) &&
          std::find(locked.begin(), locked.end(), joint.name) == locked.end())
        locked.push_back(joint.name);
    }
  }
  for (const auto& name : locked) {
    const robot::Joint& joint = *robot.findJoint(name);
    // Held where the simulation holds joints outside the arms: at 0, or the limit nearest it.
    const double position = joint.kind == robot::JointKind::Continuous ? 0.0 : std::clamp(0.0, joint.lower, joint.upper);
    c.lock_joints.push_back({name, position});
    c.joint_names.push_back(name);
    c.default_joint_position.push_back(position);
  }

  double slowest = std::numeric_limits<double>::infinity();
  for (const auto& arm : model.arms)
    for (const auto& joint : arm.chain.joints()) slowest = std::min(slowest, kin::accelerationLimit(joint));
  if (std::isfinite(slowest)) c.max_acceleration = slowest;

  // The guard keeps every sphere gap at least guard_clearance: half of it on each link.
  for (const auto& list : c.spheres) c.self_collision_buffer.push_back({list.link, 0.5 * model.controller.guard_clearance});

  // self_collision_ignore: our ignored pairs between bodies, spread over the URDF links that
  // now carry each body's spheres, and the links of one body among themselves.
  std::map<std::string, std::string> body_of;  // URDF link with spheres → moving body
  for (const auto& list : c.spheres) body_of[list.link] = robot.movingAncestor(list.link).first;
  std::set<std::pair<std::string, std::string>> ignored_bodies;
  for (const auto& pair : model.ignored_pairs) {
    const std::string a = robot.findLink(pair.link_a) ? robot.movingAncestor(pair.link_a).first : pair.link_a;
    const std::string b = robot.findLink(pair.link_b) ? robot.movingAncestor(pair.link_b).first : pair.link_b;
    ignored_bodies.insert(std::minmax(a, b));
  }
  for (size_t i = 0; i < c.spheres.size(); ++i) {
    std::vector<std::string> others;
    for (size_t j = i + 1; j < c.spheres.size(); ++j) {
      const std::string& a = body_of[c.spheres[i].link];
      const std::string& b = body_of[c.spheres[j].link];
      if (a == b || ignored_bodies.count(std::minmax(a, b))) others.push_back(c.spheres[j].link);
    }
    if (!others.empty()) c.self_collision_ignore.push_back({c.spheres[i].link, others});
  }
  return c;
}

config::XrdfDescription xrdfDescription(const robot::RobotModel& robot, const config::ControlDocument& model) {
  const config::CuroboRobotConfig c = curoboRobotConfig(robot, model);
  config::XrdfDescription d;
  d.robot_name = c.robot_name;
  d.urdf_path = c.urdf_path;
  d.base_link = c.base_link;
  d.tool_frames = c.tool_frames;
  d.geometry_group = (c.robot_name.empty() ? std::string("robot") : c.robot_name) + "_spheres";
  d.spheres = c.spheres;
  for (const auto& list : c.spheres) d.collision_buffer.push_back({list.link, c.collision_sphere_buffer});
  d.self_collision_buffer = c.self_collision_buffer;
  d.self_collision_ignore = c.self_collision_ignore;
  auto fileOrder = [&](const std::string& joint) { return robot.findJoint(joint)->file_order; };
  for (size_t i = 0; i < c.joint_names.size(); ++i) d.default_joint_positions.push_back({c.joint_names[i], c.default_joint_position[i]});
  // The converter locks every actuated joint outside the c-space, also those outside the tree
  // it builds, at its default (else 0): give each one, held where the simulation holds it.
  for (const auto& joint : robot.joints()) {
    if (!joint.movable() || !joint.mimic.empty()) continue;
    if (std::find(c.joint_names.begin(), c.joint_names.end(), joint.name) != c.joint_names.end()) continue;
    const double position = joint.kind == robot::JointKind::Continuous ? 0.0 : std::clamp(0.0, joint.lower, joint.upper);
    d.default_joint_positions.push_back({joint.name, position});
  }
  std::stable_sort(d.default_joint_positions.begin(), d.default_joint_positions.end(),
                   [&](const auto& a, const auto& b) { return fileOrder(a.first) < fileOrder(b.first); });
  for (const auto& arm : model.arms)
    for (const auto& joint : arm.chain.joints()) d.cspace.push_back({joint.name, kin::accelerationLimit(joint), c.max_jerk});
  std::stable_sort(d.cspace.begin(), d.cspace.end(),
                   [&](const auto& a, const auto& b) { return fileOrder(a.name) < fileOrder(b.name); });
  return d;
}

}  // namespace sg::model
