// The bounded projection (DESIGN 2.6): a sweep of the planned speed ‖v_o‖ from 0 to 0.3 m/s
// in 1000 steps at a fixed repulsion. The command must be continuous in v_o (from the at-rest
// fallback at 0), |s| within its documented limit, the angular part never faster than
// planned, and in guarded mode the repulsion along the pair normal never below what the
// at-rest fallback gives. The paper's unbounded s is shown for contrast.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sphereguard/runtime/controller.h"
#include "sphereguard/runtime/formulas.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

Eigen::MatrixXd tipJacobian(const ModelArm& arm, const JointVector& q) {
  kin::ChainPose pose(arm.chain.dof());
  arm.chain.forward(q, pose);
  Eigen::MatrixXd jacobian(6, arm.chain.dof());
  arm.chain.tipJacobian(pose, jacobian);
  return jacobian;
}

Eigen::MatrixXd pointJacobian(const ModelArm& arm, const JointVector& q, int sphere) {
  kin::ChainPose pose(arm.chain.dof());
  arm.chain.forward(q, pose);
  const int frame = arm.spheres[static_cast<size_t>(sphere)].frame;
  Eigen::MatrixXd partial(3, frame);
  arm.chain.pointJacobian(pose, frame, test::sphereCenter(arm, q, sphere), partial);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(3, arm.chain.dof());
  jacobian.leftCols(frame) = partial;
  return jacobian;
}

Eigen::VectorXd dampedSolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& y, double lambda) {
  Eigen::MatrixXd gram = jacobian * jacobian.transpose();
  gram.diagonal().array() += lambda * lambda;
  return jacobian.transpose() * gram.ldlt().solve(y);
}

struct SweepResult {
  double largest_step = 0;          // max ‖q̇(v_k+1) − q̇(v_k)‖ over the sweep [rad/s]
  double largest_step_at = 0;
  double at_rest_error = 0;         // ‖q̇(0) − (q̇_rep + J⁺ẋ_o)‖
  double largest_scale = 0;         // max |s|
  double floor_shortfall = 0;       // max of (at-rest normal speed − command's), left arm
  double angular_excess = 0;        // max ‖ω_cmd‖ − ‖ω_o‖ − ‖ω_rep‖ (left arm)
  double largest_raw_scale = 0;     // the paper's unbounded s over the sweep
  int velocity_limited = 0;
};

SweepResult sweep(config::ControllerMode mode, const Eigen::Vector3d& direction, bool print = false,
                  double from = 0.0, double to = 0.3) {
  config::ControlModel source = test::makeTwoArmModel(10, mode);
  // A fixed repulsion: in guarded mode the repulsion answers the plans' approach, which here
  // grows with the swept speed; the sweep is about the projection, so the cap is turned off.
  RuntimeOptions options;
  options.approach_share = 0;  // the sigmoid alone
  const ControllerModel model(source, options);
  const test::RepulsingPosture posture = test::findRepulsingPosture(model, 5);
  Controller controller(model);
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  input.arms[kLeft].q = posture.q[0];
  input.arms[kRight].q = posture.q[1];
  const double lambda = model.parameters().damping;
  const Eigen::MatrixXd tip = tipJacobian(model.arm(kLeft), posture.q[0]);
  const Eigen::MatrixXd point = pointJacobian(model.arm(kLeft), posture.q[0], posture.pair.sphere_a);
  const Eigen::Vector3d u = (test::sphereCenter(model.arm(kLeft), posture.q[0], posture.pair.sphere_a) -
                             test::sphereCenter(model.arm(kRight), posture.q[1], posture.pair.sphere_b))
                                .normalized();
  SweepResult result;
  JointVector previous;
  const Eigen::Vector3d angular(0.3, -0.2, 0.4);
  for (int step = 0; step <= 1000; ++step) {
    const double speed = from + (to - from) * step / 1000.0;
    Twist plan;
    plan.head<3>() = speed * direction.normalized();
    plan.tail<3>() = angular;
    input.arms[kLeft].twist = plan;
    input.arms[kRight].twist.setZero();
    controller.reset();  // the same state each step (no yielding memory)
    controller.update(input, output);
    const JointVector& qdot = output.qdot[kLeft];
    const JointVector& repulsion = controller.workspace().arms[kLeft].qdot_repulsion;
    const ArmDiagnostics& diagnostics = output.diagnostics.arms[kLeft];
    result.velocity_limited += diagnostics.velocity_scale < 1.0;
    if (step > 0 && (qdot - previous).norm() > result.largest_step) {
      result.largest_step = (qdot - previous).norm();
      result.largest_step_at = speed;
    }
    previous = qdot;
    const Eigen::VectorXd plan_only = dampedSolve(tip, plan, lambda);
    if (step == 0 && from == 0.0) result.at_rest_error = (Eigen::VectorXd(qdot) - (Eigen::VectorXd(repulsion) + plan_only)).norm();
    result.largest_scale = std::max(result.largest_scale, std::abs(diagnostics.s));
    const double at_rest_normal = u.dot(point * Eigen::VectorXd(repulsion));
    const double command_normal = u.dot(point * (Eigen::VectorXd(qdot) - plan_only));
    result.floor_shortfall = std::max(result.floor_shortfall, at_rest_normal - command_normal);
    const double angular_rep = (tip.bottomRows<3>() * Eigen::VectorXd(repulsion)).norm();
    result.angular_excess = std::max(result.angular_excess, (tip.bottomRows<3>() * Eigen::VectorXd(qdot)).norm() -
                                                                angular.norm() - angular_rep);
    if (speed > 0) {
      const Eigen::Vector3d rep_tip = tip.topRows<3>() * Eigen::VectorXd(repulsion);
      result.largest_raw_scale = std::max(result.largest_raw_scale, std::abs(projectionScale(rep_tip, plan.head<3>())));
    }
    if (print && step % 100 == 0)
      std::printf("  v_o %.3f m/s: s %+.3f blend %.3f |qdot| %.4f floor added %.4f m/s\n", speed, diagnostics.s,
                  diagnostics.blend, qdot.norm(), diagnostics.floor_added);
  }
  return result;
}

TEST(RuntimeProjection, SweepOfThePlannedSpeedIsContinuousAndBounded) {
  const double limit = RuntimeOptions{}.projection_scale_limit;
  // Toward the other arm (the repulsion opposes the plan: s < 0 near rest) and sideways.
  for (const Eigen::Vector3d& direction : {Eigen::Vector3d(0, -1, 0.2), Eigen::Vector3d(1, 0, 0.3)}) {
    for (const auto mode : {config::ControllerMode::Guarded, config::ControllerMode::Paper}) {
      const SweepResult r = sweep(mode, direction, mode == config::ControllerMode::Guarded);
      std::printf("sweep %s, direction (%.1f %.1f %.1f): largest step %.5f rad/s at %.4f m/s, |s| <= %.3f "
                  "(paper's raw s up to %.3g), at-rest error %.2e, floor shortfall %.2e m/s, angular excess %.2e, "
                  "velocity-limited steps %d\n",
                  config::controllerModeName(mode), direction.x(), direction.y(), direction.z(), r.largest_step,
                  r.largest_step_at, r.largest_scale, r.largest_raw_scale, r.at_rest_error, r.floor_shortfall,
                  r.angular_excess, r.velocity_limited);
      // Continuous: the largest step of the sweep shrinks with the step. Around where it was
      // largest, steps 100 times finer move the command at least 20 times less (a jump would
      // not shrink at all).
      EXPECT_LT(r.largest_step, 0.1);
      const double width = 0.3 / 1000.0;
      const SweepResult fine = sweep(mode, direction, false, std::max(0.0, r.largest_step_at - width),
                                     r.largest_step_at + width);
      EXPECT_LT(fine.largest_step, r.largest_step / 20) << "near " << r.largest_step_at << " m/s";
      EXPECT_LT(r.at_rest_error, 1e-9);  // at rest: q̇_rep + J⁺ẋ_o exactly
      EXPECT_LE(r.largest_scale, limit);
      // ‖ω‖ ≤ ‖ω_o‖ (+ what the repulsion itself turns); in guarded mode the floor's joint
      // motion may turn the tool too.
      if (mode == config::ControllerMode::Paper) {
        EXPECT_LE(r.angular_excess, 1e-9);
      }
      EXPECT_EQ(r.velocity_limited, 0);   // the floor is stated before the limits
      if (mode == config::ControllerMode::Guarded) {
        EXPECT_LE(r.floor_shortfall, 1e-9);
      }
      EXPECT_GT(r.largest_raw_scale, 50.0);  // the unbounded paper formula near rest
    }
  }
}

TEST(RuntimeProjection, BoundedScaleAndBlendByHand) {
  const Eigen::Vector3d r(0, 0.2, 0);
  EXPECT_EQ(boundedProjectionScale(r, Eigen::Vector3d::Zero(), 5), 1.0);
  EXPECT_NEAR(boundedProjectionScale(r, Eigen::Vector3d(0, 0.1, 0), 5), 3.0, 1e-15);   // 1 + 0.2/0.1
  EXPECT_NEAR(boundedProjectionScale(r, Eigen::Vector3d(0, -0.1, 0), 5), -1.0, 1e-15);  // 1 − 0.2/0.1
  EXPECT_EQ(boundedProjectionScale(r, Eigen::Vector3d(0, -0.01, 0), 5), -5.0);          // 1 − 20, clamped
  EXPECT_EQ(projectionBlend(0.0, 0.05), 0.0);
  EXPECT_NEAR(projectionBlend(0.025, 0.05), 0.5, 1e-15);
  EXPECT_EQ(projectionBlend(0.05, 0.05), 1.0);
  EXPECT_EQ(projectionBlend(0.3, 0.05), 1.0);
  Twist plan;
  plan << 0.1, 0, 0, 0, 0, 1.0;
  const Twist reversed = projectedTwist(plan, -3.0);
  EXPECT_NEAR(reversed[0], -0.3, 1e-15);  // s on the linear part
  EXPECT_NEAR(reversed[5], -1.0, 1e-15);  // clamp(s, −1, 1) on the angular part
  EXPECT_NEAR(projectedTwist(plan, 2.0)[5], 1.0, 1e-15);
}

}  // namespace
}  // namespace sg::runtime
