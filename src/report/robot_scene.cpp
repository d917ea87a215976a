#include "sphereguard/report/robot_scene.h"

#include "sphereguard/report/style.h"

namespace sg::report {

std::map<std::string, Eigen::Isometry3d> linkPoses(const robot::RobotModel& robot,
                                                   const std::map<std::string, double>& joint_values) {
  std::map<std::string, Eigen::Isometry3d> poses;
  // links() lists parents before children, so every parent pose exists when needed.
  for (const auto& link : robot.links()) {
    if (link.parent_joint.empty()) {
      poses[link.name] = Eigen::Isometry3d::Identity();
      continue;
    }
    const robot::Joint* joint = robot.findJoint(link.parent_joint);
    if (joint == nullptr || poses.count(joint->parent_link) == 0) {
      poses[link.name] = robot.zeroPose(link.name);
      continue;
    }
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    const auto it = joint_values.find(joint->name);
    const double q = it == joint_values.end() ? 0.0 : it->second;
    if (joint->kind == robot::JointKind::Revolute || joint->kind == robot::JointKind::Continuous)
      motion.linear() = Eigen::AngleAxisd(q, joint->axis.normalized()).toRotationMatrix();
    else if (joint->kind == robot::JointKind::Prismatic)
      motion.translation() = joint->axis.normalized() * q;
    poses[link.name] = poses[joint->parent_link] * joint->origin * motion;
  }
  return poses;
}

RobotBodies::RobotBodies(const robot::RobotModel& robot, robot::GeometryKind kind) : robot_(&robot) {
  for (const auto& link : robot.links()) {
    if (robot.movingAncestor(link.name).first != link.name) continue;  // merged into its body
    Body body{link.name, robot.rigidBodyMesh(link.name, kind)};
    if (!body.mesh.empty()) bodies_.push_back(std::move(body));
  }
}

Scene RobotBodies::scene(const std::map<std::string, Eigen::Isometry3d>& poses, const fit::SphereSet* spheres,
                         double sphere_alpha) const {
  Scene scene;
  for (const auto& body : bodies_) {
    const auto it = poses.find(body.link);
    scene.meshes.push_back({&body.mesh, it == poses.end() ? Eigen::Isometry3d::Identity() : it->second, style::kMesh});
  }
  if (spheres == nullptr) return scene;
  int link_index = 0;
  for (const auto& link : spheres->links) {
    const auto it = poses.find(link.link);
    if (it == poses.end()) continue;
    for (const auto& s : link.spheres) {
      SceneSphere sphere;
      sphere.center = it->second * s.center;
      sphere.radius = s.radius;
      sphere.color = style::sphereColor(link_index);
      sphere.fill_alpha = sphere_alpha;
      sphere.outline_width = 1.2;
      scene.spheres.push_back(sphere);
    }
    ++link_index;
  }
  return scene;
}

}  // namespace sg::report
