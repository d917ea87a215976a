#include "sphereguard/runtime/controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "sphereguard/runtime/formulas.h"
#include "sphereguard/runtime/guard.h"
#include "sphereguard/runtime/joint_limits.h"
#include "sphereguard/runtime/pair_scan.h"
#include "sphereguard/runtime/yielding.h"

namespace sg::runtime {
namespace {

// The guard re-solves at most this often when its command breaks pairs it did not guard.
constexpr int kGuardRounds = 3;
// Damping of the null-space term's scalar gain (its response a = eᵀJ_c N J_cᵀe is about the
// squared lever of the null-space motion on the control point, 0.01-0.3 m² on arm-sized
// chains): where a is below about this, the null space cannot move the point and is left alone.
constexpr double kNullSpaceDamping = 0.01;

bool inputIsValid(const ControllerModel& model, const Input& input) {
  const double tolerance = model.options().position_tolerance;
  for (int a = 0; a < kArmCount; ++a) {
    const ArmInput& arm_input = input.arms[static_cast<size_t>(a)];
    const ModelArm& arm = model.arm(a);
    if (arm_input.q.size() != arm.chain.dof()) return false;
    if (!arm_input.q.allFinite() || !arm_input.twist.allFinite()) return false;
    for (Eigen::Index k = 0; k < arm_input.q.size(); ++k)
      if (arm_input.q[k] < arm.lower[k] - tolerance || arm_input.q[k] > arm.upper[k] + tolerance) return false;
  }
  return true;
}

void setSafeCommand(const ControllerModel& model, Output& output) {
  for (int a = 0; a < kArmCount; ++a) output.qdot[static_cast<size_t>(a)].setZero(model.dof(a));
}

// Where arm `arm`'s joints start in the stacked command [q̇_L; q̇_R].
int commandOffset(const ControllerModel& model, int arm) { return arm == kLeft ? 0 : model.dof(kLeft); }

// Linear Jacobian of sphere `sphere_index`'s center into arm.point_jacobian (3 × frame),
// kept while the same sphere is asked for again within the tick.
int computePointJacobian(const ControllerModel& model, Workspace& workspace, int arm_index, int sphere_index) {
  const ModelSphere& sphere = model.arm(arm_index).spheres[static_cast<size_t>(sphere_index)];
  ArmWorkspace& arm = workspace.arms[static_cast<size_t>(arm_index)];
  if (arm.point_jacobian_sphere == sphere_index) return sphere.frame;
  arm.point_jacobian_sphere = sphere_index;
  arm.point_jacobian.resize(3, sphere.frame);
  if (sphere.frame > 0)
    model.arm(arm_index).chain.pointJacobian(arm.pose, sphere.frame, arm.centers.col(sphere_index),
                                             arm.point_jacobian);
  return sphere.frame;
}

// q̇_rep[1..frame] += J_c⁺ push; distal joints untouched (DESIGN 2.5).
void addPointRepulsion(const ControllerModel& model, Workspace& workspace, int arm_index, int sphere_index,
                       const Eigen::Vector3d& push) {
  const int frame = computePointJacobian(model, workspace, arm_index, sphere_index);
  if (frame == 0) return;  // a sphere on the base link cannot be moved
  ArmWorkspace& arm = workspace.arms[static_cast<size_t>(arm_index)];
  dampedLeastSquares<3>(arm.point_jacobian, push, model.parameters().damping, arm.llt3, arm.solve_result);
  arm.qdot_repulsion.head(frame) += arm.solve_result;
}

// The left (a) control point gets v·u, the right (b) one −v·u, u from b to a (DESIGN 2.4).
void addPairRepulsion(const ControllerModel& model, Workspace& workspace, const SpherePair& pair, double speed) {
  const Eigen::Vector3d u = repulsionDirection(pairCenterA(model, workspace, pair), pairCenterB(model, workspace, pair),
                                               model.fallbackDirection());
  addPointRepulsion(model, workspace, pair.arm_a, pair.sphere_a, speed * u);
  if (pair.arm_b != kBodyArm) addPointRepulsion(model, workspace, pair.arm_b, pair.sphere_b, -speed * u);
}

// The control point of `arm` in the closest pair and the direction it is pushed (+u for
// end a, −u for end b); sphere −1 when the arm carries no end of it.
struct ControlPoint {
  int sphere = -1;
  Eigen::Vector3d push = Eigen::Vector3d::Zero();
};
ControlPoint controlPointOf(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair, int arm) {
  ControlPoint point;
  if (pair.arm_a < 0) return point;
  const Eigen::Vector3d u = repulsionDirection(pairCenterA(model, workspace, pair), pairCenterB(model, workspace, pair),
                                               model.fallbackDirection());
  // An intra-arm pair has both ends on this arm; its a end stands for it.
  if (pair.arm_a == arm) {
    point.sphere = pair.sphere_a;
    point.push = u;
  } else if (pair.arm_b == arm) {
    point.sphere = pair.sphere_b;
    point.push = -u;
  }
  return point;
}

// DESIGN 2.6c: joint motion in the null space of J_e that moves the control point along its
// push direction at `speed`: q̇ = κ·N·J_cᵀe with N the null-space projector, κ from the
// point's response a = eᵀJ_c N J_cᵀe, damped where the null space has no leverage.
// Returns the separation speed it gives the control point.
double addNullSpaceRepulsion(const ControllerModel& model, Workspace& workspace, int arm_index,
                             const ControlPoint& point, double speed) {
  ArmWorkspace& arm = workspace.arms[static_cast<size_t>(arm_index)];
  const int frame = computePointJacobian(model, workspace, arm_index, point.sphere);
  if (frame == 0 || !(speed > 0.0)) return 0.0;
  const int dof = model.dof(arm_index);
  JointVector direction = JointVector::Zero(dof);
  direction.head(frame) = arm.point_jacobian.transpose() * point.push;
  // The exact null space: J_eᵀ = QR, and Q's columns past the first six are orthogonal to
  // J_e's rows, so N = Q₂Q₂ᵀ moves no end effector at all (a damped I − J⁺J would leak
  // λ²/(σ² + λ²) of the motion into it). An arm with six joints or fewer has none.
  if (dof <= 6) return 0.0;
  arm.null_qr.compute(arm.tip_jacobian.transpose());
  JointVector coordinates = arm.null_qr.householderQ().transpose() * direction;
  coordinates.head(6).setZero();
  const JointVector null_direction = arm.null_qr.householderQ() * coordinates;
  const double response = direction.dot(null_direction);
  if (!(response > 0.0)) return 0.0;
  const double kappa = speed * response / (response * response + kNullSpaceDamping * kNullSpaceDamping);
  arm.qdot_command += kappa * null_direction;
  return kappa * response;
}

// Guarded mode: the command's repulsive part (q̇ − J_e⁺ẋ_o) must move the control point
// along its push direction at least as fast as q̇_rep does at rest; a shortfall is made up
// by the least joint motion J_cᵀe·shortfall/‖J_cᵀe‖². Returns what was added [m/s].
double applyRepulsionFloor(const ControllerModel& model, Workspace& workspace, int arm_index, const ControlPoint& point,
                           double share) {
  ArmWorkspace& arm = workspace.arms[static_cast<size_t>(arm_index)];
  const int frame = computePointJacobian(model, workspace, arm_index, point.sphere);
  if (frame == 0) return 0.0;
  JointVector lever = JointVector::Zero(frame);
  lever.noalias() = arm.point_jacobian.transpose() * point.push;
  const double lever2 = lever.squaredNorm();
  if (!(lever2 > 1e-12)) return 0.0;
  const double at_rest = lever.dot(arm.qdot_repulsion.head(frame));
  const double now = lever.dot((arm.qdot_command - arm.qdot_plan).head(frame));
  const double shortfall = share * (at_rest - now);
  if (!(shortfall > 0.0)) return 0.0;
  arm.qdot_command.head(frame) += (shortfall / lever2) * lever;
  return shortfall;
}

// q̇ = J_e⁺ẋ for one arm, at its position limits. A joint within one tick's full-speed travel
// of a limit that the solution would drive past what the box allows is held at the box's
// bound, and the other joints solve for the rest of ẋ (J_e without that column). Clamping
// it after the solve instead would leave the tool off its path: an arm reaching for a target
// at the edge of its range then dithers against the limit and stops short of the target.
void solveTwist(const ControllerModel& model, Workspace& workspace, int arm_index, const JointVector& q,
                const Twist& twist, JointVector& out) {
  ArmWorkspace& arm = workspace.arms[static_cast<size_t>(arm_index)];
  const ModelArm& model_arm = model.arm(arm_index);
  applyDampedPseudoInverse<6>(arm.tip_jacobian, arm.llt6, twist, out);
  bool held_any = false;
  std::array<bool, kMaxDof> held{};
  Twist rest = twist;
  for (Eigen::Index k = 0; k < out.size(); ++k) {
    const double near = model_arm.max_velocity[k] * model.dt();
    const bool past_upper = out[k] > arm.box_upper[k] && model_arm.upper[k] - q[k] < near;
    const bool past_lower = out[k] < arm.box_lower[k] && q[k] - model_arm.lower[k] < near;
    if (!past_upper && !past_lower) continue;
    if (!held_any) arm.limited_jacobian = arm.tip_jacobian;
    held_any = true;
    held[static_cast<size_t>(k)] = true;
    arm.held[k] = past_upper ? arm.box_upper[k] : arm.box_lower[k];
    rest -= arm.tip_jacobian.col(k) * arm.held[k];
    arm.limited_jacobian.col(k).setZero();
  }
  if (!held_any) return;
  factorDampedGram<6>(arm.limited_jacobian, model.parameters().damping, arm.limited_factor);
  applyDampedPseudoInverse<6>(arm.limited_jacobian, arm.limited_factor, rest, out);
  for (Eigen::Index k = 0; k < out.size(); ++k)
    if (held[static_cast<size_t>(k)]) out[k] = arm.held[k];
}

// The plan alone, q̇_plan = J_e⁺ẋ_o, of both arms and its velocity field (for the guarded
// repulsion and for judging progress).
void computePlanMotions(const ControllerModel& model, Workspace& workspace, const Input& input) {
  for (int a = 0; a < kArmCount; ++a) {
    ArmWorkspace& arm = workspace.arms[static_cast<size_t>(a)];
    solveTwist(model, workspace, a, input.arms[static_cast<size_t>(a)].q, input.arms[static_cast<size_t>(a)].twist,
               arm.qdot_plan);
    computeArmMotion(model.arm(a), arm.pose, arm.qdot_plan, arm.motion);
  }
}

// Guarded mode: the speed at which the plans close a pair's gap (needs computePlanMotions).
double planClosingSpeed(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair) {
  const Eigen::Vector3d a = pairCenterA(model, workspace, pair);
  const Eigen::Vector3d b = pairCenterB(model, workspace, pair);
  const Eigen::Vector3d normal = repulsionDirection(a, b, model.fallbackDirection());
  const ModelSphere& sphere_a = model.arm(pair.arm_a).spheres[static_cast<size_t>(pair.sphere_a)];
  Eigen::Vector3d relative = workspace.arms[static_cast<size_t>(pair.arm_a)].motion.pointVelocity(sphere_a.frame, a);
  if (pair.arm_b != kBodyArm) {
    const ModelSphere& sphere_b = model.arm(pair.arm_b).spheres[static_cast<size_t>(pair.sphere_b)];
    relative -= workspace.arms[static_cast<size_t>(pair.arm_b)].motion.pointVelocity(sphere_b.frame, b);
  }
  return -normal.dot(relative);
}

// Guarded mode: the repulsion of a pair answers its approach. It is the sigmoid, but at most
// approach_share of the speed at which the plans close the gap, split over the pair's moving
// ends. The guard keeps every gap open on its own; the repulsion is there to slow an approach
// early and smoothly. At full strength it would cancel slow approaches altogether: an arm
// whose goal lies inside the other arm's repulsion zone would stop short of it for good, and
// two arms creeping toward their goals would hold each other still.
double answeringSpeed(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair, double sigmoid) {
  const double ends = pair.arm_b == kBodyArm ? 1.0 : 2.0;
  const double closing = planClosingSpeed(model, workspace, pair);
  return std::clamp(model.options().approach_share * closing / ends, 0.0, sigmoid);
}

// The pairs the repulsion acts on this tick and each one's share of it (sum 1): the closest
// pair alone, or in guarded mode those near the minimum (RuntimeOptions::pair_blend).
struct RepulsionPairs {
  std::array<SpherePair, ClosestPair::kNearPairs> pairs{};
  std::array<double, ClosestPair::kNearPairs> shares{};
  int count = 0;
};

RepulsionPairs repulsionPairs(const ControllerModel& model, const ClosestPair& closest) {
  RepulsionPairs result;
  const double width = model.options().pair_blend;
  const bool blend = model.parameters().mode == config::ControllerMode::Guarded && width > 0.0 && closest.near_count > 1;
  if (!blend) {
    result.pairs[0] = closest.pair;
    result.shares[0] = 1.0;
    result.count = closest.beta < 1.0 ? 1 : 0;
    return result;
  }
  double total = 0.0;
  for (int i = 0; i < closest.near_count; ++i) {
    const double weight = 1.0 - (closest.near_beta[static_cast<size_t>(i)] - closest.near_beta[0]) / width;
    if (!(weight > 0.0)) break;  // sorted: the rest are further still
    result.pairs[static_cast<size_t>(i)] = closest.near[static_cast<size_t>(i)];
    result.shares[static_cast<size_t>(i)] = weight;
    total += weight;
    ++result.count;
  }
  for (int i = 0; i < result.count; ++i) result.shares[static_cast<size_t>(i)] /= total;
  return result;
}

// One arm's nominal command (steps 5-6 of the header) into arm.qdot_command.
// What the null-space term works on for one arm: the closest left/right pair whose sphere on
// this arm the null space can move, and its repulsive speed (0: nothing to do).
struct NullSpaceTarget {
  SpherePair pair;
  double speed = 0;
};

void armCommand(const ControllerModel& model, Workspace& workspace, const Input& input, int arm_index, bool collision,
                bool yielding, const RepulsionPairs& repulsion, const NullSpaceTarget& null_target,
                Diagnostics& diagnostics) {
  const config::ControllerParameters& parameters = model.parameters();
  const RuntimeOptions& options = model.options();
  const ModelArm& arm = model.arm(arm_index);
  ArmWorkspace& arm_workspace = workspace.arms[static_cast<size_t>(arm_index)];
  ArmDiagnostics& arm_diagnostics = diagnostics.arms[static_cast<size_t>(arm_index)];
  const ArmInput& arm_input = input.arms[static_cast<size_t>(arm_index)];
  const Twist& plan = arm_input.twist;
  const bool repulsed = arm_workspace.qdot_repulsion.squaredNorm() > 0.0;

  if (collision) {
    arm_workspace.qdot_command = arm_workspace.qdot_repulsion;
    arm_diagnostics.s = 0.0;
  } else if (yielding) {
    retreatVelocity(model, workspace, arm_index, arm_input.q, arm_workspace.qdot_command);
    arm_workspace.qdot_command += arm_workspace.qdot_repulsion;
  } else {
    const Eigen::Vector3d planned_linear = plan.head<3>();
    const double planned_speed = planned_linear.norm();
    const Twist repulsion_twist = arm_workspace.tip_jacobian.lazyProduct(arm_workspace.qdot_repulsion);
    const double w = projectionBlend(planned_speed, options.blend_speed);
    double s = 1.0;
    if (repulsed && planned_speed > 0.0) {
      arm_diagnostics.gamma = projectionAngle(repulsion_twist.head<3>(), planned_linear);
      s = boundedProjectionScale(repulsion_twist.head<3>(), planned_linear, options.projection_scale_limit);
    }
    arm_diagnostics.s = s;
    arm_diagnostics.blend = w;
    arm_diagnostics.at_rest = !(planned_speed > 0.0);
    const Twist blended = (1.0 - w) * plan + w * projectedTwist(plan, s);
    solveTwist(model, workspace, arm_index, arm_input.q, blended, arm_workspace.qdot_command);
    if (w < 1.0) arm_workspace.qdot_command += (1.0 - w) * arm_workspace.qdot_repulsion;
    if (parameters.nullspace && null_target.speed > 0.0) {
      const ControlPoint point = controlPointOf(model, workspace, null_target.pair, arm_index);
      if (point.sphere >= 0)
        arm_diagnostics.nullspace_speed = addNullSpaceRepulsion(model, workspace, arm_index, point, null_target.speed);
    }
    if (repulsed && parameters.mode == config::ControllerMode::Guarded) {
      for (int i = 0; i < repulsion.count; ++i) {
        const ControlPoint point = controlPointOf(model, workspace, repulsion.pairs[static_cast<size_t>(i)], arm_index);
        if (point.sphere >= 0)
          arm_diagnostics.floor_added +=
              applyRepulsionFloor(model, workspace, arm_index, point, repulsion.shares[static_cast<size_t>(i)]);
      }
    }
  }
  if (!arm_workspace.qdot_command.allFinite()) arm_workspace.qdot_command.setZero();
  arm_diagnostics.velocity_scale = scaleToVelocityLimits(arm_workspace.qdot_command, arm.max_velocity);
  clampToBox(arm_workspace.qdot_command, arm_workspace.box_lower, arm_workspace.box_upper);
}

// Fills guard constraint row c for `pair`: ḋ = n̂ᵀ(J_a q̇_A − J_b q̇_B).
void setGuardConstraint(const ControllerModel& model, Workspace& workspace, int c, const SpherePair& pair) {
  GuardProblem& problem = workspace.guard;
  const Eigen::Vector3d a = pairCenterA(model, workspace, pair);
  const Eigen::Vector3d b = pairCenterB(model, workspace, pair);
  const Eigen::Vector3d normal = repulsionDirection(a, b, model.fallbackDirection());
  GuardConstraint& constraint = problem.constraints[static_cast<size_t>(c)];
  constraint = GuardConstraint{};
  const ModelSphere& sphere_a = model.arm(pair.arm_a).spheres[static_cast<size_t>(pair.sphere_a)];
  const double radius_b = pair.arm_b == kBodyArm ? model.body()[static_cast<size_t>(pair.sphere_b)].radius
                                                  : model.arm(pair.arm_b).spheres[static_cast<size_t>(pair.sphere_b)].radius;
  const double gap = (a - b).norm() - sphere_a.radius - radius_b;
  constraint.gap = gap - model.parameters().guard_clearance;
  problem.rows.row(c).setZero();

  const int frame_a = computePointJacobian(model, workspace, pair.arm_a, pair.sphere_a);
  constraint.offset_a = commandOffset(model, pair.arm_a);
  constraint.columns_a = frame_a;
  constraint.reach_a = sphere_a.reach;
  if (frame_a > 0)
    problem.rows.row(c).segment(constraint.offset_a, frame_a) +=
        normal.transpose().lazyProduct(workspace.arms[static_cast<size_t>(pair.arm_a)].point_jacobian);
  if (pair.arm_b != kBodyArm) {
    const int frame_b = computePointJacobian(model, workspace, pair.arm_b, pair.sphere_b);
    constraint.offset_b = commandOffset(model, pair.arm_b);
    constraint.columns_b = frame_b;
    constraint.reach_b = model.arm(pair.arm_b).spheres[static_cast<size_t>(pair.sphere_b)].reach;
    if (frame_b > 0)
      problem.rows.row(c).segment(constraint.offset_b, frame_b) -=
          normal.transpose().lazyProduct(workspace.arms[static_cast<size_t>(pair.arm_b)].point_jacobian);
  }
}

void computeMotions(const ControllerModel& model, Workspace& workspace, const BothArmsVector& command) {
  const int left_dof = model.dof(kLeft);
  for (int a = 0; a < kArmCount; ++a) {
    ArmWorkspace& arm = workspace.arms[static_cast<size_t>(a)];
    arm.solve_result = a == kLeft ? command.head(left_dof) : command.segment(left_dof, model.dof(kRight));
    computeArmMotion(model.arm(a), arm.pose, arm.solve_result, arm.motion);
  }
}

// Acceleration limits (guard.h): the braking command of both arms from their previous
// commands (a common stop time, every joint reaching zero together), and the guard's
// horizon grown by half the longest stop time any command in this tick's box can need. A
// command can add at most dt to the previous stop time (|q̇ − q̇_prev| ≤ a·dt) and needs at
// most max v/a. Without acceleration limits both stay as they were: zero and H.
void prepareBraking(const ControllerModel& model, Workspace& workspace) {
  double previous_stop = 0.0, longest_stop = 0.0;
  for (int a = 0; a < kArmCount; ++a) {
    const ModelArm& arm = model.arm(a);
    previous_stop = std::max(previous_stop, proportionalStopTime(workspace.memory[static_cast<size_t>(a)].previous_command,
                                                                 arm.max_acceleration));
    longest_stop = std::max(longest_stop, arm.longest_stop_time);
  }
  workspace.stop_time = std::min(previous_stop + model.dt(), longest_stop);
  workspace.guard.horizon = model.horizon() + 0.5 * workspace.stop_time;
  for (int a = 0; a < kArmCount; ++a) {
    ArmWorkspace& arm = workspace.arms[static_cast<size_t>(a)];
    brakingCommand(workspace.memory[static_cast<size_t>(a)].previous_command, previous_stop, model.dt(), arm.solve_result);
    clampToBox(arm.solve_result, arm.box_lower, arm.box_upper);
    workspace.braking_command.segment(commandOffset(model, a), model.dof(a)) = arm.solve_result;
  }
  workspace.guard.anchor = workspace.braking_command;
}

// With acceleration limits the last resort scales toward the braking command: the largest
// s ∈ [0, 1] for which braking + s·(command − braking) breaks no promise of any pair (each
// pair's slack is concave in s, so the good s form an interval; bisection).
double anchoredScale(const ControllerModel& model, Workspace& workspace, const BothArmsVector& command,
                     Diagnostics& diagnostics) {
  const BothArmsVector& anchor = workspace.braking_command;
  BothArmsVector& trial = workspace.joint_command;
  auto keeps = [&](double s) {
    trial = anchor + s * (command - anchor);
    computeMotions(model, workspace, trial);
    const ScanResult check = scanGuardPairs(model, workspace, ScanPurpose::Check);
    diagnostics.guard_pairs_checked += check.pairs_checked;
    return check.violations == 0;
  };
  return largestKeepingScale(keeps, 12);  // s to 1/4096 of the step: each try is a full scan
}

// Step 7: every pair checked under the nominal command; when some would lose more than the
// promise allows, the QP on the most urgent ones, then every pair checked again under its
// solution (pairs it breaks join the QP while there is room), and a final scaling for the rest.
// `carry`: add the faded last correction first (RuntimeOptions::guard_memory); not in a
// predicted collision, which answers with the repulsion alone.
void applyGuardStep(const ControllerModel& model, Workspace& workspace, bool carry, Diagnostics& diagnostics) {
  const int left_dof = model.dof(kLeft);
  const int right_dof = model.dof(kRight);
  BothArmsVector& command = workspace.joint_command;
  BothArmsVector unguarded(left_dof + right_dof);
  unguarded << workspace.arms[kLeft].qdot_command, workspace.arms[kRight].qdot_command;
  const double memory = model.options().guard_memory;
  if (carry && memory > 0.0) {
    for (int a = 0; a < kArmCount; ++a) {
      ArmWorkspace& arm = workspace.arms[static_cast<size_t>(a)];
      arm.qdot_command += memory * workspace.guard_correction.segment(commandOffset(model, a), model.dof(a));
      clampToBox(arm.qdot_command, arm.box_lower, arm.box_upper);
    }
  }
  command.head(left_dof) = workspace.arms[kLeft].qdot_command;
  command.tail(right_dof) = workspace.arms[kRight].qdot_command;
  computeMotions(model, workspace, command);
  const ScanResult selection = scanGuardPairs(model, workspace, ScanPurpose::Select);
  diagnostics.guard_violations = selection.violations;
  diagnostics.guard_pairs_checked = selection.pairs_checked;
  if (selection.violations > 0) {
    GuardProblem& problem = workspace.guard;
    problem.lower.head(left_dof) = workspace.arms[kLeft].box_lower;
    problem.lower.tail(right_dof) = workspace.arms[kRight].box_lower;
    problem.upper.head(left_dof) = workspace.arms[kLeft].box_upper;
    problem.upper.tail(right_dof) = workspace.arms[kRight].box_upper;
    // While an arm yields, the correction goes to it first (RuntimeOptions::passer_guard_share).
    problem.inverse_weight.setOnes(left_dof + right_dof);
    const int yielder = workspace.yield.phase == YieldPhase::Free ? -1 : workspace.yield.yielder;
    if (yielder >= 0) {
      const int passer = 1 - yielder;
      problem.inverse_weight.segment(commandOffset(model, passer), model.dof(passer))
          .setConstant(model.options().passer_guard_share);
    }
    const BothArmsVector nominal = command;
    int built = 0;
    double scale = 1.0;
    for (int round = 0; round < kGuardRounds; ++round) {
      for (; built < workspace.guard_pair_count; ++built)
        setGuardConstraint(model, workspace, built, workspace.guard_pairs[static_cast<size_t>(built)]);
      problem.count = built;
      command = nominal;
      applyGuard(problem, command);
      computeMotions(model, workspace, command);
      const ScanResult check = scanGuardPairs(model, workspace, ScanPurpose::Verify);
      diagnostics.guard_pairs_checked += check.pairs_checked;
      scale = check.scale;
      if (check.added == 0 || round + 1 == kGuardRounds) break;
    }
    if (scale < 1.0) {
      if (workspace.braking_command.squaredNorm() > 0.0) {
        const BothArmsVector solved = command;
        scale = anchoredScale(model, workspace, solved, diagnostics);
        command = workspace.braking_command + scale * (solved - workspace.braking_command);
      } else {
        command *= scale;
      }
    }
    diagnostics.guard_acted = true;
    diagnostics.guard_scale = scale < 1.0 ? scale : 1.0;
    if (!command.allFinite()) {
      command = workspace.braking_command;
      diagnostics.guard_scale = 0.0;
    }
    workspace.arms[kLeft].qdot_command = command.head(left_dof);
    workspace.arms[kRight].qdot_command = command.tail(right_dof);
  }
  workspace.guard_correction.head(left_dof) = workspace.arms[kLeft].qdot_command - unguarded.head(left_dof);
  workspace.guard_correction.tail(right_dof) = workspace.arms[kRight].qdot_command - unguarded.tail(right_dof);
  diagnostics.guard_pair_count = workspace.guard_pair_count;
  for (int c = 0; c < workspace.guard_pair_count; ++c) {
    const SpherePair& pair = workspace.guard_pairs[static_cast<size_t>(c)];
    diagnostics.guard_pairs[static_cast<size_t>(c)] = pair;
    const double radius_a = model.arm(pair.arm_a).spheres[static_cast<size_t>(pair.sphere_a)].radius;
    const double radius_b = pair.arm_b == kBodyArm ? model.body()[static_cast<size_t>(pair.sphere_b)].radius
                                                    : model.arm(pair.arm_b).spheres[static_cast<size_t>(pair.sphere_b)].radius;
    diagnostics.guard_gaps[static_cast<size_t>(c)] =
        (pairCenterA(model, workspace, pair) - pairCenterB(model, workspace, pair)).norm() - radius_a - radius_b;
  }
}

}  // namespace

const char* statusName(Status status) {
  switch (status) {
    case Status::Ok: return "ok";
    case Status::Repulsing: return "repulsing";
    case Status::Yielding: return "yielding";
    case Status::Stopped: return "stopped";
    case Status::PredictedCollision: return "predicted_collision";
    case Status::InvalidInput: return "invalid_input";
  }
  return "invalid_input";
}

Status update(const ControllerModel& model, Workspace& workspace, const Input& input, Output& output) {
  const config::ControllerParameters& parameters = model.parameters();
  Diagnostics& diagnostics = output.diagnostics;
  diagnostics = Diagnostics{};
  if (!inputIsValid(model, input)) {
    setSafeCommand(model, output);
    for (int a = 0; a < kArmCount; ++a) workspace.memory[static_cast<size_t>(a)].previous_command.setZero();
    workspace.guard_correction.setZero();
    diagnostics.beta_min = std::numeric_limits<double>::quiet_NaN();  // not evaluated
    output.status = Status::InvalidInput;
    return output.status;
  }

  // 1. Kinematics of both arms (and the factorization of J_e J_eᵀ + λ²I every solve uses).
  for (int a = 0; a < kArmCount; ++a) {
    const ModelArm& arm = model.arm(a);
    ArmWorkspace& arm_workspace = workspace.arms[static_cast<size_t>(a)];
    arm.chain.forward(input.arms[static_cast<size_t>(a)].q, arm_workspace.pose);
    arm_workspace.point_jacobian_sphere = -1;  // of the last tick's pose
    arm.chain.tipJacobian(arm_workspace.pose, arm_workspace.tip_jacobian);
    factorDampedGram<6>(arm_workspace.tip_jacobian, parameters.damping, arm_workspace.llt6);
    for (size_t i = 0; i < arm.spheres.size(); ++i)
      arm_workspace.centers.col(static_cast<Eigen::Index>(i)) =
          arm_workspace.pose.frames[static_cast<size_t>(arm.spheres[i].frame)] * arm.spheres[i].center;
    arm_workspace.qdot_repulsion.setZero(arm.chain.dof());
    velocityBox(input.arms[static_cast<size_t>(a)].q, workspace.memory[static_cast<size_t>(a)].previous_command,
                arm.lower, arm.upper, arm.max_velocity, arm.max_acceleration, model.dt(), arm_workspace.box_lower,
                arm_workspace.box_upper);
  }
  prepareBraking(model, workspace);
  updateGroupCenters(model, workspace);
  updateBlockGaps(model, workspace);
  computePlanMotions(model, workspace, input);

  // 2. β_min and its pair.
  const ClosestPair closest = findClosestPair(model, workspace);
  diagnostics.beta_min = closest.beta;
  diagnostics.pair = closest.pair;

  // 3. Yielding.
  observeArms(model, workspace, input);
  const int yielder = updateYielding(model, workspace, input, closest);
  diagnostics.yielding_arm = yielder;
  diagnostics.blocked_time = workspace.yield.blocked_ticks * model.dt();
  for (int a = 0; a < kArmCount; ++a) {
    diagnostics.arms[static_cast<size_t>(a)].progress = workspace.memory[static_cast<size_t>(a)].progress;
    diagnostics.arms[static_cast<size_t>(a)].blocked = workspace.memory[static_cast<size_t>(a)].blocked;
  }

  // 4. Repulsion on the control points (guarded: at most a share of the pair's approach).
  const bool predicted_collision = closest.beta <= 0.0;
  const bool guarded = parameters.mode == config::ControllerMode::Guarded;
  auto pairSpeed = [&](const SpherePair& pair, double beta) {
    const double sigmoid = repulsiveSpeed(beta, parameters.v_max, parameters.alpha);
    const bool answers = guarded && model.options().approach_share > 0.0 && beta > 0.0 && sigmoid > 0.0;
    return answers ? answeringSpeed(model, workspace, pair, sigmoid) : sigmoid;
  };
  const double speed = pairSpeed(closest.pair, closest.beta);
  diagnostics.repulsive_speed = speed;
  const RepulsionPairs repulsion = repulsionPairs(model, closest);
  if (parameters.all_active_pairs) {
    if (closest.beta < 1.0)
      forEachActivePair(model, workspace, [&](const SpherePair& pair, double beta) {
        const double pair_speed = pairSpeed(pair, beta);
        if (pair_speed > 0.0) addPairRepulsion(model, workspace, pair, pair_speed);
      });
  } else if (repulsion.count == 1) {
    if (speed > 0.0) addPairRepulsion(model, workspace, closest.pair, speed);
  } else {
    for (int i = 0; i < repulsion.count; ++i) {
      const double pair_speed = repulsion.shares[static_cast<size_t>(i)] *
                                pairSpeed(repulsion.pairs[static_cast<size_t>(i)], closest.near_beta[static_cast<size_t>(i)]);
      if (pair_speed > 0.0) addPairRepulsion(model, workspace, repulsion.pairs[static_cast<size_t>(i)], pair_speed);
    }
  }

  // 5-6. Each arm's command: projection (or retreat), null space, floor, limits.
  std::array<NullSpaceTarget, kArmCount> null_targets{};
  if (parameters.nullspace)
    for (int a = 0; a < kArmCount; ++a)
      if (closest.elbow_beta[static_cast<size_t>(a)] < 1.0) {
        null_targets[static_cast<size_t>(a)].pair = closest.elbow_pair[static_cast<size_t>(a)];
        // The full sigmoid: motion in the null space leaves the planned path and speed alone, so
        // it need not be held to a share of the approach.
        null_targets[static_cast<size_t>(a)].speed =
            repulsiveSpeed(closest.elbow_beta[static_cast<size_t>(a)], parameters.v_max, parameters.alpha);
      }
  for (int a = 0; a < kArmCount; ++a)
    armCommand(model, workspace, input, a, predicted_collision, a == yielder, repulsion,
               null_targets[static_cast<size_t>(a)], diagnostics);

  // 7. The guard.
  if (parameters.mode == config::ControllerMode::Guarded)
    applyGuardStep(model, workspace, !predicted_collision, diagnostics);

  for (int a = 0; a < kArmCount; ++a) {
    output.qdot[static_cast<size_t>(a)] = workspace.arms[static_cast<size_t>(a)].qdot_command;
    workspace.memory[static_cast<size_t>(a)].previous_command = output.qdot[static_cast<size_t>(a)];
  }
  recordPaths(model, workspace, input, yielder);

  if (predicted_collision)
    output.status = Status::PredictedCollision;
  else if (diagnostics.guard_acted && diagnostics.guard_scale < 1e-6)
    output.status = Status::Stopped;
  else if (yielder >= 0)
    output.status = Status::Yielding;
  else if (closest.beta < 1.0 || diagnostics.guard_acted)
    output.status = Status::Repulsing;
  else
    output.status = Status::Ok;
  return output.status;
}

Controller::Controller(ControllerModel model) : model_(std::move(model)), workspace_(model_) {}

Input Controller::makeInput() const {
  Input input;
  for (int a = 0; a < kArmCount; ++a) {
    input.arms[static_cast<size_t>(a)].q.setZero(model_.dof(a));
    input.arms[static_cast<size_t>(a)].twist.setZero();
  }
  return input;
}

Output Controller::makeOutput() const {
  Output output;
  for (int a = 0; a < kArmCount; ++a) output.qdot[static_cast<size_t>(a)].setZero(model_.dof(a));
  return output;
}

}  // namespace sg::runtime
