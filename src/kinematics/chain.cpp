#include "kinematics/chain.h"

#include <cassert>
#include <utility>

namespace sg::kin {

const char* jointTypeName(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "revolute";
}

void ChainPose::resize(int dof) {
  frames.assign(static_cast<size_t>(dof) + 1, Eigen::Isometry3d::Identity());
  axes.setZero(3, dof);
  origins.setZero(3, dof);
}

Chain::Chain(std::string base_link, Eigen::Isometry3d mount, std::vector<ChainJoint> joints, std::string tip_link,
             Eigen::Isometry3d tip_offset)
    : base_link_(std::move(base_link)),
      mount_(mount),
      joints_(std::move(joints)),
      tip_link_(std::move(tip_link)),
      tip_offset_(tip_offset) {
  for (auto& joint : joints_) joint.axis.normalize();
}

int Chain::frameOfLink(const std::string& link) const {
  if (link == base_link_) return 0;
  for (size_t k = 0; k < joints_.size(); ++k)
    if (joints_[k].link == link) return static_cast<int>(k) + 1;
  return -1;
}

void Chain::forward(const Eigen::Ref<const Eigen::VectorXd>& q, ChainPose& pose) const {
  assert(q.size() == dof() && static_cast<int>(pose.frames.size()) == dof() + 1);
  pose.frames[0] = mount_;
  for (int k = 0; k < dof(); ++k) {
    const ChainJoint& joint = joints_[static_cast<size_t>(k)];
    const Eigen::Isometry3d joint_frame = pose.frames[static_cast<size_t>(k)] * joint.origin;
    pose.origins.col(k) = joint_frame.translation();
    pose.axes.col(k) = joint_frame.linear() * joint.axis;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (joint.type == JointType::Prismatic)
      motion.translation() = joint.axis * q[k];
    else
      motion.linear() = Eigen::AngleAxisd(q[k], joint.axis).toRotationMatrix();
    pose.frames[static_cast<size_t>(k) + 1] = joint_frame * motion;
  }
  pose.tip = pose.frames.back() * tip_offset_;
}

void Chain::tipJacobian(const ChainPose& pose, Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  assert(jacobian.rows() == 6 && jacobian.cols() == dof());
  const Eigen::Vector3d tip = pose.tip.translation();
  for (int k = 0; k < dof(); ++k) {
    const Eigen::Vector3d axis = pose.axes.col(k);
    if (joints_[static_cast<size_t>(k)].type == JointType::Prismatic) {
      jacobian.col(k).head<3>() = axis;
      jacobian.col(k).tail<3>().setZero();
    } else {
      jacobian.col(k).head<3>() = axis.cross(tip - pose.origins.col(k));
      jacobian.col(k).tail<3>() = axis;
    }
  }
}

void Chain::pointJacobian(const ChainPose& pose, int frame, const Eigen::Vector3d& point,
                          Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  assert(frame >= 0 && frame <= dof() && jacobian.rows() == 3 && jacobian.cols() == frame);
  for (int k = 0; k < frame; ++k) {
    const Eigen::Vector3d axis = pose.axes.col(k);
    if (joints_[static_cast<size_t>(k)].type == JointType::Prismatic)
      jacobian.col(k) = axis;
    else
      jacobian.col(k) = axis.cross(point - pose.origins.col(k));
  }
}

}  // namespace sg::kin
