#include "sphereguard/robot/tree_kinematics.h"

namespace sg::robot {

TreeKinematics::TreeKinematics(const RobotModel& robot) {
  for (size_t i = 0; i < robot.links().size(); ++i) link_index_[robot.links()[i].name] = i;
  for (const auto& link : robot.links()) {
    Step step;
    if (!link.parent_joint.empty()) {
      step.joint = robot.findJoint(link.parent_joint);
      step.parent = static_cast<int>(link_index_.at(step.joint->parent_link));
      if (step.joint->movable()) step.variable = static_cast<int>(movable_.size()), movable_.push_back(step.joint);
    }
    steps_.push_back(step);
  }
}

void TreeKinematics::poses(const std::vector<double>& q, std::vector<Eigen::Isometry3d>& out) const {
  // Links are in tree order (parents first), so one pass suffices.
  out.resize(steps_.size());
  for (size_t i = 0; i < steps_.size(); ++i) {
    const Step& step = steps_[i];
    if (step.joint == nullptr) {
      out[i] = Eigen::Isometry3d::Identity();
      continue;
    }
    Eigen::Isometry3d pose = out[static_cast<size_t>(step.parent)] * step.joint->origin;
    if (step.variable >= 0) {
      const double value = q[static_cast<size_t>(step.variable)];
      if (step.joint->kind == JointKind::Prismatic)
        pose.translate(step.joint->axis.normalized() * value);
      else
        pose.rotate(Eigen::AngleAxisd(value, step.joint->axis.normalized()));
    }
    out[i] = pose;
  }
}

}  // namespace sg::robot
