#pragma once
/// @file
/// The mutable half of the runtime controller (Pinocchio's Data): every buffer one tick
/// needs, sized once for a ControllerModel, and the little the controller remembers from one
/// tick to the next (each arm's recorded path and progress, the yielding state). update()
/// only writes into these.
#include "sphereguard/runtime/formulas.h"
#include <Eigen/QR>
#include <array>
#include <cstdint>

#include "sphereguard/kinematics/chain.h"
#include "sphereguard/runtime/controller_model.h"
#include "sphereguard/runtime/guard.h"
#include "sphereguard/runtime/runtime_types.h"

namespace sg::runtime {

/// The velocity field of every frame of one arm under one joint command q̇: a point p fixed
/// to frame k moves at linear[k] + angular[k] × p (root frame), and travel[k] = Σ_{j≤k} |q̇_j|.
struct ArmMotion {
  std::array<Eigen::Vector3d, kMaxDof + 1> angular{};  ///< ω of frame k
  std::array<Eigen::Vector3d, kMaxDof + 1> linear{};   ///< velocity of the root-frame origin moving with frame k
  std::array<double, kMaxDof + 1> travel{};            ///< Σ_{j≤k} |q̇_j|
  /// Velocity of the point p (root frame) fixed to frame `frame`.
  Eigen::Vector3d pointVelocity(int frame, const Eigen::Vector3d& p) const {
    return linear[static_cast<size_t>(frame)] + angular[static_cast<size_t>(frame)].cross(p);
  }
};

/// One arm's per-tick buffers.
struct ArmWorkspace {
  kin::ChainPose pose;                 ///< forward kinematics of the current q
  TipJacobian tip_jacobian;            ///< J_e, 6 × n
  PointJacobian point_jacobian;        ///< J_c of the control point being processed, 3 × frame
  /// The sphere point_jacobian belongs to (−1: none yet this tick). The repulsion, the
  /// floor and the guard's constraint of one tick mostly ask for the same sphere.
  int point_jacobian_sphere = -1;
  Eigen::Matrix3Xd centers;            ///< world sphere centers p_i, one column per sphere
  JointVector qdot_repulsion;          ///< q̇_rep
  JointVector qdot_plan;               ///< J_e⁺ẋ_o: the plan alone
  JointVector qdot_command;            ///< q̇ after projection and limits
  JointVector solve_result;            ///< scratch of the damped least-squares solves
  JointVector box_lower;               ///< velocity box of this tick (velocity and position limits): lower
  JointVector box_upper;               ///< ... and upper bounds
  ArmMotion motion;                    ///< velocity field of the command being checked by the guard
  Eigen::Matrix3Xd sphere_velocities;  ///< each sphere center's velocity under that command
  Eigen::VectorXd sphere_curvatures;   ///< each sphere's reach·travel², the guard's curvature factor
  /// The scan the two above were computed for (they are computed on demand; 0: never).
  Eigen::Matrix<std::uint64_t, Eigen::Dynamic, 1> sphere_motion_stamps;
  /// J_e with the columns of joints held at a position limit zeroed, its factor, and the
  /// joints' held velocities (solveTwist in controller.cpp).
  TipJacobian limited_jacobian;
  GramFactor<6> limited_factor;        ///< of limited_jacobian
  JointVector held;                    ///< the held joints' velocities
  GramFactor<3> llt3;                  ///< of J_c J_cᵀ + λ²I, per control point
  GramFactor<6> llt6;                  ///< of J_e J_eᵀ + λ²I, once per tick
  /// QR of J_eᵀ: its last n − 6 Householder directions span the null space of J_e (nullspace).
  Eigen::HouseholderQR<Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, kMaxDof, 6>> null_qr;
};

/// What one arm remembers between ticks: its recorded path (a stack of joint positions, the
/// newest on top, one per history_spacing of tool travel; the oldest are dropped when full),
/// and how fast its tool has been progressing along its plan.
struct ArmMemory {
  Eigen::MatrixXd path;                ///< dof × history_capacity, a ring buffer
  int path_first = 0;                  ///< column of the oldest point
  int path_size = 0;                   ///< points recorded
  Eigen::Vector3d last_recorded_tip = Eigen::Vector3d::Zero();  ///< tool position at the newest point
  bool has_previous = false;           ///< a previous tick is remembered
  JointVector previous_q;              ///< joint positions of the previous tick
  Eigen::Vector3d previous_tip = Eigen::Vector3d::Zero();  ///< tool position of the previous tick
  Eigen::Vector3d previous_direction = Eigen::Vector3d::Zero();  ///< unit planned direction (0 when idle)
  double progress = 0;                 ///< [m/s] averaged tool speed along the plan
  double planned_speed = 0;            ///< [m/s] ‖v_o‖ of this tick
  bool idle = true;                    ///< planned speed below RuntimeOptions::idle_speed
  bool blocked = false;                ///< wants to move, makes no progress
  /// The joint command this arm was last given (zero after reset): the acceleration limits
  /// are counted from it.
  JointVector previous_command;
};

/// Where the yielding layer is (DESIGN 2.6b).
enum class YieldPhase {
  Free,       ///< nobody yields
  Retreat,    ///< the yielding arm backs off along its path
  Hold,       ///< ... and waits there while the other arm passes
};

/// The yielding layer's state between ticks.
struct YieldMemory {
  YieldPhase phase = YieldPhase::Free;  ///< free, retreating or holding
  int yielder = -1;                    ///< the arm that yields (−1: none)
  int blocked_ticks = 0;               ///< consecutive ticks of a mutual block
  int phase_ticks = 0;                 ///< ticks since the yield began (or the roles swapped)
  int hold_ticks = 0;                  ///< consecutive ticks in Hold
  int episodes = 0;                    ///< yield decisions since the last reset
  int conflict_episodes = 0;           ///< yields begun (from Free) since the arms last stood apart
  int apart_ticks = 0;                 ///< consecutive ticks the arms have not interacted
};

/// Everything update() writes: per-tick buffers and what the controller remembers between
/// ticks. Make one per model; it is not shared between threads.
class Workspace {
 public:
  /// Sized for `model` (the only allocation; update() makes none).
  explicit Workspace(const ControllerModel& model);
  /// Forgets every arm's recorded path and the yielding state (a new task, or the robot was
  /// moved by something else), and takes both arms to be at rest. The first update after
  /// construction starts from this state.
  void reset();
  /// The same, with the arms moving at these joint velocities (the acceleration limits of the
  /// next tick count from them). False, and the arms taken to be at rest, when a vector does
  /// not have its arm's dof entries or is not finite.
  bool reset(const JointVector& left_velocity, const JointVector& right_velocity);

  std::array<ArmWorkspace, kArmCount> arms;  ///< per-tick buffers, [kLeft], [kRight]
  std::array<ArmMemory, kArmCount> memory;   ///< what each arm remembers between ticks
  YieldMemory yield;                         ///< the yielding state
  Eigen::Matrix3Xd body_centers;       ///< the body spheres' centers (fixed), beside the arms' centers
  Eigen::Matrix3Xd group_centers;      ///< world center of each SphereGroup
  Eigen::Matrix3Xd group_starts;       ///< world start of each SphereGroup's capsule axis
  Eigen::Matrix3Xd group_ends;         ///< world end of each SphereGroup's capsule axis
  /// H·U + ½H²·reach·travel² of each group under the command being checked (guard scan): how
  /// far any of its spheres can close a gap over the horizon, U bounding their speeds.
  Eigen::VectorXd group_closing;
  /// This tick's lower bound of the gap within each PairBlock, from the bounding spheres.
  Eigen::VectorXd block_gaps;
  /// The same from the capsules (NaN until a scan needs it).
  Eigen::VectorXd block_capsule_gaps;
  int nearest_block = 0;               ///< the block of smallest β bound from the bounding spheres
  std::uint64_t scan_stamp = 0;        ///< counts the guard's scans (see ArmWorkspace::sphere_motion_stamps)
  /// Scratch of the broad phase's second level: spheres of a block that its other group's
  /// bounding sphere already proves safe, per arm and for the body (index kArmCount).
  std::array<Eigen::Matrix<bool, Eigen::Dynamic, 1>, kArmCount + 1> sphere_safe;
  GuardProblem guard;                  ///< the guard's constraints of this tick
  BothArmsVector joint_command;        ///< [q̇_L; q̇_R] through the guard
  /// Acceleration limits: the command both arms brake with when nothing better keeps the
  /// guard's promise (every joint reaching zero together), and this tick's stop time bound.
  BothArmsVector braking_command;
  double stop_time = 0;                ///< [s] bound of the stop time of any command in the box
  /// What the guard changed in the last tick's command (RuntimeOptions::guard_memory).
  BothArmsVector guard_correction;
  /// The guard's pairs of this tick, most urgent first, and their urgency key.
  std::array<SpherePair, kMaxGuardPairs> guard_pairs{};
  std::array<double, kMaxGuardPairs> guard_keys{};  ///< urgency of each guard pair (smaller: sooner)
  int guard_pair_count = 0;                         ///< guard pairs in use
};

}  // namespace sg::runtime
