#pragma once
// The nominal planner of one arm: drives the end effector to a Cartesian target (P-gain,
// speed-capped) and, when asked, towards a target orientation. Its output is the planned
// end-effector twist ẋ_o that every controller receives; a scripted path is a list of
// waypoints taken in turn.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "sphereguard/kinematics/chain.h"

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
  // Hold this orientation (root frame). None: the orientation is free, the planned angular
  // velocity is the one a position-only motion produces (see positionOnlyTwist).
  std::optional<Eigen::Matrix3d> orientation;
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
  bool holdsOrientation() const { return goal_.orientation.has_value(); }

 private:
  PlannerGoal goal_;
  PlannerParameters parameters_;
  size_t next_ = 0;
};

// The twist of the position-only motion q̇ = J_lin⁺ v (damped), with joints resting on a
// limit and pushed further into it left out: a realizable twist whose linear part is v
// wherever the free joints can produce it. Given to every controller when the goal leaves
// the orientation free, so that J_e⁺ of it moves the hand like a position-only planner.
Twist positionOnlyTwist(const kin::Chain& chain, const Eigen::VectorXd& q, const Eigen::MatrixXd& tip_jacobian,
                        const Eigen::Vector3d& v, double damping);

}  // namespace sg::sim
