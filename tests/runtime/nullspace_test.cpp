// Null-space repulsion (DESIGN 2.6c, controller.nullspace) on the 7-DOF synthetic arms: the
// term moves the control point away from the other arm while the end effector's twist stays
// what it is without the option.
#include <gtest/gtest.h>

#include <random>

#include "sphereguard/runtime/controller.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

struct Tick {
  Output output;
  double separation = 0;     // rate of the closest pair's gap under the command [m/s]
  Twist tip_left, tip_right;  // end-effector twists the commands produce
};

Tick runTick(const config::ControlModel& source, const Input& input) {
  const ControllerModel model(source);
  Controller controller(model);
  Tick tick;
  tick.output = controller.makeOutput();
  controller.update(input, tick.output);
  const SpherePair pair = tick.output.diagnostics.pair;
  const double h = 1e-7;
  const std::array<JointVector, 2> q{input.arms[0].q, input.arms[1].q};
  const std::array<JointVector, 2> moved{q[0] + h * tick.output.qdot[0], q[1] + h * tick.output.qdot[1]};
  tick.separation = (test::pairGap(model, pair, moved) - test::pairGap(model, pair, q)) / h;
  for (int a = 0; a < 2; ++a)
    (a == 0 ? tick.tip_left : tick.tip_right) =
        test::tipJacobianAt(model.arm(a), q[static_cast<size_t>(a)]) * tick.output.qdot[static_cast<size_t>(a)];
  return tick;
}

TEST(RuntimeNullSpace, MovesTheControlPointAwayKeepingTheEndEffector) {
  for (const auto mode : {config::ControllerMode::Paper, config::ControllerMode::Guarded}) {
    config::ControlModel without = test::makeTwoArmModel(10, mode);
    config::ControlModel with = without;
    with.controller.nullspace = true;
    const ControllerModel model(without);
    Controller probe(model);
    Input input = probe.makeInput();
    Output output = probe.makeOutput();
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int cases = 0;
    double gained = 0, worst_tip_change = 0;
    for (int attempt = 0; attempt < 200000 && cases < 200; ++attempt) {
      for (int a = 0; a < 2; ++a) {
        input.arms[static_cast<size_t>(a)].q = test::randomConfiguration(model.arm(a), rng);
        for (int c = 0; c < 3; ++c) input.arms[static_cast<size_t>(a)].twist[c] = 0.1 * unit(rng);
        input.arms[static_cast<size_t>(a)].twist.tail<3>().setZero();
      }
      probe.reset();
      probe.update(input, output);
      // A left/right pair in the zone, on an elbow (frame 3-5: the null space can move it),
      // nothing touching, no limit or guard in play.
      const SpherePair pair = output.diagnostics.pair;
      if (pair.arm_b != kRight || !(output.diagnostics.beta_min > 0.2 && output.diagnostics.beta_min < 0.9)) continue;
      const int frame_a = model.arm(kLeft).spheres[static_cast<size_t>(pair.sphere_a)].frame;
      if (frame_a < 3 || frame_a > 5) continue;
      const Tick plain = runTick(without, input);
      const Tick null = runTick(with, input);
      if (plain.output.diagnostics.guard_acted || null.output.diagnostics.guard_acted) continue;
      bool limited = false;
      for (const auto* tick : {&plain, &null})
        for (const auto& arm : tick->output.diagnostics.arms) limited = limited || arm.velocity_scale < 1.0;
      if (limited) continue;
      // Away from the position limits (the velocity box would clip the null-space motion),
      // and where the null space can move this control point at all.
      bool near_limit = false;
      for (int a = 0; a < 2; ++a)
        for (int j = 0; j < model.dof(a); ++j)
          near_limit = near_limit || input.arms[static_cast<size_t>(a)].q[j] < model.arm(a).lower[j] + 0.1 ||
                       input.arms[static_cast<size_t>(a)].q[j] > model.arm(a).upper[j] - 0.1;
      if (near_limit || !(null.output.diagnostics.arms[kLeft].nullspace_speed > 1e-3)) continue;
      ++cases;
      EXPECT_GT(null.output.diagnostics.arms[kLeft].nullspace_speed, 0.0);
      // The pair opens faster with the term (in guarded mode the floor may already have made up
      // the same total: then never slower, and the floor adds less).
      if (mode == config::ControllerMode::Paper) {
        EXPECT_GT(null.separation, plain.separation) << "attempt " << attempt;
      } else {
        EXPECT_GE(null.separation, plain.separation - 1e-6) << "attempt " << attempt;
      }
      gained += null.separation - plain.separation;
      // The end effectors do what they did without it (up to the damping's leakage). In
      // guarded mode the floor, which does move them, has less to add.
      if (mode == config::ControllerMode::Guarded) {
        EXPECT_LE(null.output.diagnostics.arms[kLeft].floor_added, plain.output.diagnostics.arms[kLeft].floor_added + 1e-12);
        continue;
      }
      worst_tip_change = std::max({worst_tip_change, (null.tip_left - plain.tip_left).norm(),
                                   (null.tip_right - plain.tip_right).norm()});
    }
    std::printf("null space (%s): %d cases, mean separation gained %.4f m/s, largest end-effector twist change %.2e\n",
                config::controllerModeName(mode), cases, cases ? gained / cases : 0.0, worst_tip_change);
    EXPECT_GE(cases, 50);
    EXPECT_GT(gained / std::max(cases, 1), mode == config::ControllerMode::Paper ? 0.01 : 0.0);
    if (mode == config::ControllerMode::Paper) {
      EXPECT_LT(worst_tip_change, 0.02);
    }
  }
}

}  // namespace
}  // namespace sg::runtime
