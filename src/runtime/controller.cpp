#include "runtime/controller.h"

#include <cmath>
#include <limits>
#include <utility>

#include "runtime/formulas.h"
#include "runtime/guard.h"
#include "runtime/joint_limits.h"

namespace sg::runtime {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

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

struct PairEnd {
  Eigen::Vector3d center;
  double radius;
  double margin;
};

PairEnd endA(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair) {
  const ModelSphere& sphere = model.arm(pair.arm_a).spheres[static_cast<size_t>(pair.sphere_a)];
  return {workspace.arms[static_cast<size_t>(pair.arm_a)].centers.col(pair.sphere_a), sphere.radius, sphere.margin};
}

PairEnd endB(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair) {
  if (pair.arm_b == kBodyArm) {
    const ModelBodySphere& sphere = model.body()[static_cast<size_t>(pair.sphere_b)];
    return {sphere.center, sphere.radius, sphere.margin};
  }
  const ModelSphere& sphere = model.arm(pair.arm_b).spheres[static_cast<size_t>(pair.sphere_b)];
  return {workspace.arms[static_cast<size_t>(pair.arm_b)].centers.col(pair.sphere_b), sphere.radius, sphere.margin};
}

double pairBeta(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair) {
  const PairEnd a = endA(model, workspace, pair);
  const PairEnd b = endB(model, workspace, pair);
  return sensitivityIndex(a.center, b.center, a.radius, b.radius, a.margin, b.margin);
}

// A pair's β and what the guard's β_guard is compared with: the index of the gap left above
// the guard's clearance, (d − c)/(m_i + m_j) = β − c·w with w = 1/(m_i + m_j) (β when c = 0).
struct PairIndices {
  double beta, guard_index;
};
PairIndices pairIndices(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair) {
  const PairEnd a = endA(model, workspace, pair);
  const PairEnd b = endB(model, workspace, pair);
  const double beta = sensitivityIndex(a.center, b.center, a.radius, b.radius, a.margin, b.margin);
  return {beta, beta - model.parameters().guard_clearance / (a.margin + b.margin)};
}

// Keeps the kMaxGuardPairs smallest β offered, sorted ascending (insertion into a tiny array).
void offerGuardPair(Workspace& workspace, const SpherePair& pair, double beta) {
  int count = workspace.guard_pair_count;
  if (count == kMaxGuardPairs && !(beta < workspace.guard_betas[kMaxGuardPairs - 1])) return;
  int slot = count < kMaxGuardPairs ? count : kMaxGuardPairs - 1;
  while (slot > 0 && workspace.guard_betas[static_cast<size_t>(slot - 1)] > beta) {
    workspace.guard_betas[static_cast<size_t>(slot)] = workspace.guard_betas[static_cast<size_t>(slot - 1)];
    workspace.guard_pairs[static_cast<size_t>(slot)] = workspace.guard_pairs[static_cast<size_t>(slot - 1)];
    --slot;
  }
  workspace.guard_betas[static_cast<size_t>(slot)] = beta;
  workspace.guard_pairs[static_cast<size_t>(slot)] = pair;
  if (count < kMaxGuardPairs) workspace.guard_pair_count = count + 1;
}

// Linear Jacobian of sphere `sphere_index`'s center into arm.point_jacobian (3 × frame).
int computePointJacobian(const ControllerModel& model, Workspace& workspace, int arm_index, int sphere_index) {
  const ModelSphere& sphere = model.arm(arm_index).spheres[static_cast<size_t>(sphere_index)];
  ArmWorkspace& arm = workspace.arms[static_cast<size_t>(arm_index)];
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
  const PairEnd a = endA(model, workspace, pair);
  const PairEnd b = endB(model, workspace, pair);
  const Eigen::Vector3d u = repulsionDirection(a.center, b.center, model.fallbackDirection());
  addPointRepulsion(model, workspace, pair.arm_a, pair.sphere_a, speed * u);
  if (pair.arm_b != kBodyArm) addPointRepulsion(model, workspace, pair.arm_b, pair.sphere_b, -speed * u);
}

double pairSpeed(const config::ControllerParameters& parameters, double beta) {
  return beta <= 0.0 ? parameters.v_max : repulsiveSpeed(beta, parameters.v_max, parameters.alpha);
}

void addAllActiveRepulsion(const ControllerModel& model, Workspace& workspace) {
  const auto& parameters = model.parameters();
  for (const SpherePair& pair : model.crossPairs()) {
    const double beta = workspace.beta(pair.sphere_a, pair.sphere_b);
    if (beta < 1.0) addPairRepulsion(model, workspace, pair, pairSpeed(parameters, beta));
  }
  for (const auto* pairs : {&model.intraPairs(), &model.bodyPairs()}) {
    for (const SpherePair& pair : *pairs) {
      const double beta = pairBeta(model, workspace, pair);
      if (beta < 1.0) addPairRepulsion(model, workspace, pair, pairSpeed(parameters, beta));
    }
  }
}

// Fills one guard constraint row: ḋ = n̂ᵀ(J_a q̇_A − J_b q̇_B).
void addGuardConstraint(const ControllerModel& model, Workspace& workspace, int c, const SpherePair& pair) {
  GuardProblem& problem = workspace.guard;
  const PairEnd a = endA(model, workspace, pair);
  const PairEnd b = endB(model, workspace, pair);
  const Eigen::Vector3d normal = repulsionDirection(a.center, b.center, model.fallbackDirection());
  GuardConstraint& constraint = problem.constraints[static_cast<size_t>(c)];
  constraint = GuardConstraint{};
  // The gap above the clearance the guard keeps (the gap itself when it keeps none).
  constraint.gap = (a.center - b.center).norm() - a.radius - b.radius - model.parameters().guard_clearance;
  problem.rows.row(c).setZero();

  auto offsetOf = [&](int arm) { return arm == kLeft ? 0 : model.dof(kLeft); };
  const int frame_a = computePointJacobian(model, workspace, pair.arm_a, pair.sphere_a);
  constraint.offset_a = offsetOf(pair.arm_a);
  constraint.columns_a = frame_a;
  constraint.reach_a = model.arm(pair.arm_a).spheres[static_cast<size_t>(pair.sphere_a)].reach;
  if (frame_a > 0)
    problem.rows.row(c).segment(constraint.offset_a, frame_a) +=
        normal.transpose().lazyProduct(workspace.arms[static_cast<size_t>(pair.arm_a)].point_jacobian);
  if (pair.arm_b != kBodyArm) {
    const int frame_b = computePointJacobian(model, workspace, pair.arm_b, pair.sphere_b);
    constraint.offset_b = offsetOf(pair.arm_b);
    constraint.columns_b = frame_b;
    constraint.reach_b = model.arm(pair.arm_b).spheres[static_cast<size_t>(pair.sphere_b)].reach;
    if (frame_b > 0)
      problem.rows.row(c).segment(constraint.offset_b, frame_b) -=
          normal.transpose().lazyProduct(workspace.arms[static_cast<size_t>(pair.arm_b)].point_jacobian);
  }
}

}  // namespace

const char* statusName(Status status) {
  switch (status) {
    case Status::Ok: return "ok";
    case Status::Repulsing: return "repulsing";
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
    diagnostics.beta_min = std::numeric_limits<double>::quiet_NaN();  // not evaluated
    output.status = Status::InvalidInput;
    return output.status;
  }

  // 1. Kinematics of both arms.
  for (int a = 0; a < kArmCount; ++a) {
    const ModelArm& arm = model.arm(a);
    ArmWorkspace& arm_workspace = workspace.arms[static_cast<size_t>(a)];
    arm.chain.forward(input.arms[static_cast<size_t>(a)].q, arm_workspace.pose);
    arm.chain.tipJacobian(arm_workspace.pose, arm_workspace.tip_jacobian);
    for (size_t i = 0; i < arm.spheres.size(); ++i)
      arm_workspace.centers.col(static_cast<Eigen::Index>(i)) =
          arm_workspace.pose.frames[static_cast<size_t>(arm.spheres[i].frame)] * arm.spheres[i].center;
    arm_workspace.qdot_repulsion.setZero(arm.chain.dof());
  }

  // 2. The index of every evaluated pair; β_min and the guard's candidates.
  const bool guarded = parameters.mode == config::ControllerMode::Guarded;
  double beta_min = kInfinity;
  SpherePair min_pair;
  workspace.guard_pair_count = 0;
  // `guard_index`: β less the guard's clearance (pairIndices); the guard takes the pairs
  // whose index is below β_guard, the smallest first.
  const double guard_clearance = parameters.guard_clearance;
  auto consider = [&](const SpherePair& pair, double beta, double guard_index) {
    if (beta < beta_min) {
      beta_min = beta;
      min_pair = pair;
    }
    if (guarded && guard_index < parameters.beta_guard) offerGuardPair(workspace, pair, guard_index);
  };
  const Eigen::Matrix3Xd& left_centers = workspace.arms[kLeft].centers;
  const Eigen::Matrix3Xd& right_centers = workspace.arms[kRight].centers;
  const Eigen::VectorXd& left_radii = model.arm(kLeft).radii;
  for (Eigen::Index j = 0; j < right_centers.cols(); ++j) {
    workspace.distance_column = (left_centers.colwise() - right_centers.col(j)).colwise().norm().transpose();
    workspace.beta.col(j) =
        ((workspace.distance_column.array() - left_radii.array() - model.arm(kRight).radii[j]) *
             model.crossWeight().col(j).array() +
         model.crossMask().col(j).array())
            .matrix();
    for (Eigen::Index i = 0; i < left_centers.cols(); ++i) {
      const double beta = workspace.beta(i, j);
      // crossWeight is 1/(m_i + m_j) (0 for an ignored pair, whose mask keeps β large).
      const double guard_index = beta - guard_clearance * model.crossWeight()(i, j);
      if (beta < beta_min || (guarded && guard_index < parameters.beta_guard))
        consider({kLeft, static_cast<int>(i), kRight, static_cast<int>(j)}, beta, guard_index);
    }
  }
  for (const auto* pairs : {&model.intraPairs(), &model.bodyPairs()})
    for (const SpherePair& pair : *pairs) {
      const PairIndices indices = pairIndices(model, workspace, pair);
      consider(pair, indices.beta, indices.guard_index);
    }
  diagnostics.beta_min = beta_min;
  diagnostics.pair = min_pair;

  // 3. Repulsion on the control points.
  const bool predicted_collision = beta_min <= 0.0;
  const double speed = beta_min < 1.0 ? pairSpeed(parameters, beta_min) : 0.0;
  diagnostics.repulsive_speed = speed;
  if (speed > 0.0) {
    if (parameters.all_active_pairs)
      addAllActiveRepulsion(model, workspace);
    else
      addPairRepulsion(model, workspace, min_pair, speed);
  }

  // 4. Projection onto the plan, 5. limits.
  for (int a = 0; a < kArmCount; ++a) {
    const ModelArm& arm = model.arm(a);
    ArmWorkspace& arm_workspace = workspace.arms[static_cast<size_t>(a)];
    ArmDiagnostics& arm_diagnostics = diagnostics.arms[static_cast<size_t>(a)];
    const Twist& plan = input.arms[static_cast<size_t>(a)].twist;
    const double lambda = parameters.damping;
    if (predicted_collision) {
      arm_workspace.qdot_command = arm_workspace.qdot_repulsion;
      arm_diagnostics.s = 0.0;
    } else {
      const Twist repulsion_twist = arm_workspace.tip_jacobian.lazyProduct(arm_workspace.qdot_repulsion);
      const Eigen::Vector3d planned_linear = plan.head<3>();
      const bool repulsed = arm_workspace.qdot_repulsion.squaredNorm() > 0.0;
      if (planned_linear.norm() < model.options().at_rest_speed) {
        arm_diagnostics.at_rest = true;
        dampedLeastSquares<6>(arm_workspace.tip_jacobian, plan, lambda, arm_workspace.llt6, arm_workspace.solve_result);
        arm_workspace.qdot_command = arm_workspace.qdot_repulsion + arm_workspace.solve_result;
      } else {
        double s = 1.0;
        if (repulsed) {
          arm_diagnostics.gamma = projectionAngle(repulsion_twist.head<3>(), planned_linear);
          s = projectionScale(repulsion_twist.head<3>(), planned_linear);
        }
        arm_diagnostics.s = s;
        const Twist new_twist = s * plan;
        dampedLeastSquares<6>(arm_workspace.tip_jacobian, new_twist, lambda, arm_workspace.llt6,
                              arm_workspace.solve_result);
        arm_workspace.qdot_command = arm_workspace.solve_result;
        if (parameters.nullspace && repulsed) {
          // (I − J_e⁺J_e) q̇_rep = q̇_rep − J_e⁺ ẋ_rep
          dampedLeastSquares<6>(arm_workspace.tip_jacobian, repulsion_twist, lambda, arm_workspace.llt6,
                                arm_workspace.solve_result);
          arm_workspace.qdot_command += arm_workspace.qdot_repulsion - arm_workspace.solve_result;
        }
      }
    }
    if (!arm_workspace.qdot_command.allFinite()) arm_workspace.qdot_command.setZero();
    arm_diagnostics.velocity_scale = scaleToVelocityLimits(arm_workspace.qdot_command, arm.max_velocity);
    velocityBox(input.arms[static_cast<size_t>(a)].q, arm.lower, arm.upper, arm.max_velocity, model.dt(),
                arm_workspace.box_lower, arm_workspace.box_upper);
    clampToBox(arm_workspace.qdot_command, arm_workspace.box_lower, arm_workspace.box_upper);
  }

  // 6. The guard.
  if (guarded && workspace.guard_pair_count > 0) {
    GuardProblem& problem = workspace.guard;
    const int left_dof = model.dof(kLeft);
    const int right_dof = model.dof(kRight);
    problem.count = workspace.guard_pair_count;
    for (int c = 0; c < problem.count; ++c) {
      addGuardConstraint(model, workspace, c, workspace.guard_pairs[static_cast<size_t>(c)]);
      diagnostics.guard_pairs[static_cast<size_t>(c)] = workspace.guard_pairs[static_cast<size_t>(c)];
      diagnostics.guard_gaps[static_cast<size_t>(c)] = problem.constraints[static_cast<size_t>(c)].gap;
    }
    diagnostics.guard_pair_count = problem.count;
    problem.lower.head(left_dof) = workspace.arms[kLeft].box_lower;
    problem.lower.tail(right_dof) = workspace.arms[kRight].box_lower;
    problem.upper.head(left_dof) = workspace.arms[kLeft].box_upper;
    problem.upper.tail(right_dof) = workspace.arms[kRight].box_upper;
    workspace.joint_command.head(left_dof) = workspace.arms[kLeft].qdot_command;
    workspace.joint_command.tail(right_dof) = workspace.arms[kRight].qdot_command;
    const GuardResult result = applyGuard(problem, workspace.joint_command);
    workspace.arms[kLeft].qdot_command = workspace.joint_command.head(left_dof);
    workspace.arms[kRight].qdot_command = workspace.joint_command.tail(right_dof);
    diagnostics.guard_acted = result.acted;
    diagnostics.guard_scale = result.scale;
  }

  for (int a = 0; a < kArmCount; ++a) output.qdot[static_cast<size_t>(a)] = workspace.arms[static_cast<size_t>(a)].qdot_command;

  if (predicted_collision)
    output.status = Status::PredictedCollision;
  else if (diagnostics.guard_acted && diagnostics.guard_scale < 1e-6)
    output.status = Status::Stopped;
  else if (beta_min < 1.0 || diagnostics.guard_acted)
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
