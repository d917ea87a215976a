#pragma once
// The nominal planner of one arm: drives the end effector to a Cartesian target (P-gain,
// speed-capped) and, when asked, towards a target orientation. Its output is the planned
// end-effector twist ẋ_o that every controller receives; a scripted path is a list of
// waypoints taken in turn.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace sg::sim {

using Twist = Eigen::Matrix<double, 6, 1>;  // rows 0-2 linear [m/s], 3-5 angular [rad/s], root frame

struct PlannerParameters {
  double gain = 1.5;               // [1/s] P-gain on the position error
  double max_speed = 0.2;          // [m/s] cap on ‖v_o‖
  double angular_gain = 1.5;       // [1/s]
  double max_angular_speed = 0.5;  // [rad/s]
  double tolerance = 0.01;         // [m] a target (or waypoint) is reached within this distance
};

struct PlannerGoal {
  std::vector<Eigen::Vector3d> waypoints;        // last one is the target; at least one
  std::optional<Eigen::Matrix3d> orientation;    // hold this orientation (root frame); none: ω = 0
};

class NominalPlanner {
 public:
  NominalPlanner() = default;
  NominalPlanner(PlannerGoal goal, PlannerParameters parameters);

  // Planned twist at the current tool pose; advances to the next waypoint once the current
  // one is within tolerance.
  Twist plan(const Eigen::Isometry3d& tool);
  const Eigen::Vector3d& target() const { return goal_.waypoints.back(); }
  const Eigen::Vector3d& currentWaypoint() const { return goal_.waypoints[next_]; }
  const PlannerParameters& parameters() const { return parameters_; }

 private:
  PlannerGoal goal_;
  PlannerParameters parameters_;
  size_t next_ = 0;
};

}  // namespace sg::sim
