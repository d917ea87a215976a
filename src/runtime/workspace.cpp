#include "runtime/workspace.h"

namespace sg::runtime {

Workspace::Workspace(const ControllerModel& model) {
  for (int a = 0; a < kArmCount; ++a) {
    ArmWorkspace& arm = arms[static_cast<size_t>(a)];
    const int dof = model.dof(a);
    arm.pose.resize(dof);
    arm.tip_jacobian.setZero(6, dof);
    arm.point_jacobian.setZero(3, dof);
    arm.centers.setZero(3, static_cast<Eigen::Index>(model.arm(a).spheres.size()));
    arm.qdot_repulsion.setZero(dof);
    arm.qdot_command.setZero(dof);
    arm.solve_result.setZero(dof);
    arm.box_lower.setZero(dof);
    arm.box_upper.setZero(dof);
  }
  beta.setConstant(model.crossMask().rows(), model.crossMask().cols(), 0.0);
  distance_column.setZero(model.crossMask().rows());
  guard.size = model.dof(kLeft) + model.dof(kRight);
  guard.rows.setZero(kMaxGuardPairs, guard.size);
  guard.lower.setZero(guard.size);
  guard.upper.setZero(guard.size);
  guard.dt = model.dt();
  guard.gain = model.options().guard_gain;
  joint_command.setZero(guard.size);
}

}  // namespace sg::runtime
