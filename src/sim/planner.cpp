#include "sim/planner.h"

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

}  // namespace sg::sim
