#pragma once
// The mutable half of the runtime controller (Pinocchio's Data): every buffer one tick
// needs, sized once for a ControllerModel. update() only writes into these.
#include <Eigen/Cholesky>
#include <array>

#include "kinematics/chain.h"
#include "runtime/controller_model.h"
#include "runtime/guard.h"
#include "runtime/runtime_types.h"

namespace sg::runtime {

struct ArmWorkspace {
  kin::ChainPose pose;                 // forward kinematics of the current q
  TipJacobian tip_jacobian;            // J_e, 6 × n
  PointJacobian point_jacobian;        // J_c of the control point being processed, 3 × frame
  Eigen::Matrix3Xd centers;            // world sphere centers p_i, one column per sphere
  JointVector qdot_repulsion;          // q̇_rep
  JointVector qdot_command;            // q̇ after projection and limits
  JointVector solve_result;            // scratch of the damped least-squares solves
  JointVector box_lower, box_upper;    // velocity box of this tick (velocity and position limits)
  Eigen::LLT<Eigen::Matrix3d> llt3;
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt6;
};

class Workspace {
 public:
  explicit Workspace(const ControllerModel& model);

  std::array<ArmWorkspace, kArmCount> arms;
  Eigen::MatrixXd beta;                // B = [β_ij], n_left × n_right (+inf for pairs not evaluated)
  Eigen::VectorXd distance_column;     // scratch: distances of the left centers to one right center
  GuardProblem guard;                  // the guard's constraints of this tick
  BothArmsVector joint_command;        // [q̇_L; q̇_R] through the guard
  // The guard's candidate pairs: the kMaxGuardPairs smallest β below β_guard, sorted.
  std::array<SpherePair, kMaxGuardPairs> guard_pairs{};
  std::array<double, kMaxGuardPairs> guard_betas{};
  int guard_pair_count = 0;
};

}  // namespace sg::runtime
