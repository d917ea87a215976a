#include "sphereguard/kinematics/chain.h"

#include <cassert>
#include <cmath>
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
  moments.setZero(3, dof);
}

Chain::Chain(std::string base_link, Eigen::Isometry3d mount, std::vector<ChainJoint> joints, std::string tip_link,
             Eigen::Isometry3d tip_offset)
    : base_link_(std::move(base_link)),
      mount_(mount),
      joints_(std::move(joints)),
      tip_link_(std::move(tip_link)),
      tip_offset_(tip_offset) {
  for (auto& joint : joints_) {
    joint.axis.normalize();
    JointShape shape;
    shape.origin_unrotated = joint.origin.linear() == Eigen::Matrix3d::Identity();
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(joint.axis[axis]) == 1.0 && joint.axis[(axis + 1) % 3] == 0.0 && joint.axis[(axis + 2) % 3] == 0.0) {
        shape.coordinate_axis = axis;
        shape.axis_sign = joint.axis[axis];
      }
    shapes_.push_back(shape);
  }
}

int Chain::frameOfLink(const std::string& link) const {
  if (link == base_link_) return 0;
  for (size_t k = 0; k < joints_.size(); ++k)
    if (joints_[k].link == link) return static_cast<int>(k) + 1;
  return -1;
}

namespace {

// R·Rot(axis, angle) when the axis is a coordinate axis (sign folded into the angle): only
// two columns of R change, 12 flops instead of a 3×3 product.
void rotateAboutCoordinateAxis(Eigen::Matrix3d& r, int axis, double c, double s) {
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;  // x: (y, z), y: (z, x), z: (x, y)
  const Eigen::Vector3d ca = r.col(a), cb = r.col(b);
  r.col(a) = c * ca + s * cb;
  r.col(b) = c * cb - s * ca;
}

// Rodrigues: Rot(axis, angle) for a unit axis.
Eigen::Matrix3d axisRotation(const Eigen::Vector3d& u, double c, double s) {
  const double t = 1.0 - c;
  Eigen::Matrix3d m;
  m << t * u.x() * u.x() + c, t * u.x() * u.y() - s * u.z(), t * u.x() * u.z() + s * u.y(),
      t * u.x() * u.y() + s * u.z(), t * u.y() * u.y() + c, t * u.y() * u.z() - s * u.x(),
      t * u.x() * u.z() - s * u.y(), t * u.y() * u.z() + s * u.x(), t * u.z() * u.z() + c;
  return m;
}

}  // namespace

void Chain::forward(const Eigen::Ref<const Eigen::VectorXd>& q, ChainPose& pose) const {
  assert(q.size() == dof() && static_cast<int>(pose.frames.size()) == dof() + 1);
  pose.frames[0] = mount_;
  Eigen::Matrix3d rotation = mount_.linear();
  Eigen::Vector3d position = mount_.translation();
  for (int k = 0; k < dof(); ++k) {
    const ChainJoint& joint = joints_[static_cast<size_t>(k)];
    const JointShape& shape = shapes_[static_cast<size_t>(k)];
    position.noalias() += rotation * joint.origin.translation();
    if (!shape.origin_unrotated) rotation = (rotation * joint.origin.linear()).eval();
    pose.origins.col(k) = position;
    // R·e_a is R's column a, exactly: no product for a coordinate axis.
    if (shape.coordinate_axis >= 0)
      pose.axes.col(k) = shape.axis_sign * rotation.col(shape.coordinate_axis);
    else
      pose.axes.col(k).noalias() = rotation * joint.axis;
    pose.moments.col(k) = pose.axes.col(k).cross(position);
    if (joint.type == JointType::Prismatic) {
      position += pose.axes.col(k) * q[k];
    } else {
      const double angle = shape.axis_sign * q[k];
      const double c = std::cos(angle), s = std::sin(angle);
      if (shape.coordinate_axis >= 0)
        rotateAboutCoordinateAxis(rotation, shape.coordinate_axis, c, s);
      else
        rotation = (rotation * axisRotation(joint.axis, c, s)).eval();
    }
    Eigen::Isometry3d& frame = pose.frames[static_cast<size_t>(k) + 1];
    frame.linear() = rotation;
    frame.translation() = position;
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
