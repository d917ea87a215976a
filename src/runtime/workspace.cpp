#include "sphereguard/runtime/workspace.h"

namespace sg::runtime {

Workspace::Workspace(const ControllerModel& model) {
  for (int a = 0; a < kArmCount; ++a) {
    ArmWorkspace& arm = arms[static_cast<size_t>(a)];
    const int dof = model.dof(a);
    arm.pose.resize(dof);
    arm.tip_jacobian.setZero(6, dof);
    arm.limited_jacobian.setZero(6, dof);
    arm.held.setZero(dof);
    arm.point_jacobian.setZero(3, dof);
    arm.centers.setZero(3, static_cast<Eigen::Index>(model.arm(a).spheres.size()));
    arm.sphere_velocities.setZero(3, static_cast<Eigen::Index>(model.arm(a).spheres.size()));
    arm.sphere_curvatures.setZero(static_cast<Eigen::Index>(model.arm(a).spheres.size()));
    arm.sphere_motion_stamps.setZero(static_cast<Eigen::Index>(model.arm(a).spheres.size()));
    arm.qdot_repulsion.setZero(dof);
    arm.qdot_plan.setZero(dof);
    arm.qdot_command.setZero(dof);
    arm.solve_result.setZero(dof);
    arm.box_lower.setZero(dof);
    arm.box_upper.setZero(dof);
    ArmMemory& arm_memory = memory[static_cast<size_t>(a)];
    arm_memory.path.setZero(dof, model.options().history_capacity);
    arm_memory.previous_q.setZero(dof);
    arm_memory.previous_command.setZero(dof);
  }
  for (int a = 0; a < kArmCount; ++a)
    sphere_safe[static_cast<size_t>(a)].setConstant(static_cast<Eigen::Index>(model.arm(a).spheres.size()), false);
  sphere_safe[kArmCount].setConstant(static_cast<Eigen::Index>(model.body().size()), false);
  body_centers.resize(3, static_cast<Eigen::Index>(model.body().size()));
  for (size_t i = 0; i < model.body().size(); ++i) body_centers.col(static_cast<Eigen::Index>(i)) = model.body()[i].center;
  const auto groups = static_cast<Eigen::Index>(model.groups().size());
  group_centers.setZero(3, groups);
  group_starts.setZero(3, groups);
  group_ends.setZero(3, groups);
  group_closing.setZero(groups);
  block_gaps.setZero(static_cast<Eigen::Index>(model.blocks().size()));
  block_capsule_gaps.setZero(static_cast<Eigen::Index>(model.blocks().size()));
  guard.size = model.dof(kLeft) + model.dof(kRight);
  guard.rows.setZero(kMaxGuardPairs, guard.size);
  guard.lower.setZero(guard.size);
  guard.upper.setZero(guard.size);
  guard.anchor.setZero(guard.size);
  guard.horizon = model.horizon();
  guard.gain = model.options().guard_gain;
  joint_command.setZero(guard.size);
  braking_command.setZero(guard.size);
  guard_correction.setZero(guard.size);
  reset();
}

void Workspace::reset() {
  for (ArmMemory& arm_memory : memory) {
    arm_memory.path_first = 0;
    arm_memory.path_size = 0;
    arm_memory.has_previous = false;
    arm_memory.progress = 0;
    arm_memory.planned_speed = 0;
    arm_memory.idle = true;
    arm_memory.blocked = false;
    arm_memory.previous_command.setZero();
  }
  yield = YieldMemory{};
  guard_correction.setZero();
}

bool Workspace::reset(const JointVector& left_velocity, const JointVector& right_velocity) {
  reset();
  if (left_velocity.size() != memory[kLeft].previous_command.size() ||
      right_velocity.size() != memory[kRight].previous_command.size() || !left_velocity.allFinite() ||
      !right_velocity.allFinite())
    return false;
  memory[kLeft].previous_command = left_velocity;
  memory[kRight].previous_command = right_velocity;
  return true;
}

}  // namespace sg::runtime
