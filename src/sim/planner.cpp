#include "sphereguard/sim/planner.h"

#include <Eigen/Cholesky>
#include <cassert>

namespace sg::sim {

NominalPlanner::NominalPlanner(PlannerGoal goal, PlannerParameters parameters)
    : goal_(std::move(goal)), parameters_(parameters) {
  assert(!goal_.waypoints.empty());
}

Twist NominalPlanner::plan(const Eigen::Isometry3d& tool) {
  const Eigen::Vector3d position = tool.translation();
  while (next_ + 1 < goal_.waypoints.size() && (goal_.waypoints[next_] - position).norm() < parameters_.tolerance)
    ++next_;
  Twist twist = Twist::Zero();
  Eigen::Vector3d v = parameters_.gain * (goal_.waypoints[next_] - position);
  // Intermediate waypoints are passed at full speed rather than approached asymptotically.
  if (next_ + 1 < goal_.waypoints.size() && v.norm() > 1e-12) v = v.normalized() * parameters_.max_speed;
  if (v.norm() > parameters_.max_speed) v *= parameters_.max_speed / v.norm();
  twist.head<3>() = v;
  if (goal_.orientation) {
    // Rotation error as an axis-angle vector in the root frame.
    const Eigen::AngleAxisd error(*goal_.orientation * tool.linear().transpose());
    Eigen::Vector3d w = parameters_.angular_gain * error.angle() * error.axis();
    if (w.norm() > parameters_.max_angular_speed) w *= parameters_.max_angular_speed / w.norm();
    twist.tail<3>() = w;
  }
  return twist;
}

Twist positionOnlyTwist(const kin::Chain& chain, const Eigen::VectorXd& q, const Eigen::MatrixXd& tip_jacobian,
                        const Eigen::Vector3d& v, double damping) {
  const int n = chain.dof();
  Eigen::MatrixXd linear = tip_jacobian.topRows<3>();
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(n);
  std::vector<bool> locked(static_cast<size_t>(n), false);
  // Joints that the solution drives into a limit they rest on are removed, one pass per joint at most.
  for (int pass = 0; pass <= n; ++pass) {
    Eigen::Matrix3d gram = linear * linear.transpose();
    gram.diagonal().array() += damping * damping;
    qdot = linear.transpose() * gram.ldlt().solve(v);
    bool changed = false;
    for (int k = 0; k < n; ++k) {
      const auto& joint = chain.joints()[static_cast<size_t>(k)];
      if (locked[static_cast<size_t>(k)] || joint.type == kin::JointType::Continuous || !(joint.upper > joint.lower))
        continue;
      const double span = 1e-6 * (joint.upper - joint.lower);
      if ((q[k] <= joint.lower + span && qdot[k] < 0) || (q[k] >= joint.upper - span && qdot[k] > 0)) {
        locked[static_cast<size_t>(k)] = true;
        linear.col(k).setZero();
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (int k = 0; k < n; ++k)
    if (locked[static_cast<size_t>(k)]) qdot[k] = 0;
  Twist twist;
  twist.head<3>() = v;
  twist.tail<3>() = tip_jacobian.bottomRows<3>() * qdot;
  return twist;
}

}  // namespace sg::sim
