// The controller on a one-arm robot: the arm guards against its own body (a base, a
// torso, a table sphere), the empty right arm takes an empty q and gives an empty command.
// By hand on a slider, and the guard's one-tick promise on random ticks of a 7-DOF arm.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sphereguard/common/error.h"
#include "sphereguard/runtime/controller.h"
#include "sphereguard/runtime/formulas.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

constexpr double kDamped = 1.0025;  // 1 + λ² for λ = 0.05

// One slider along world x from the origin (range [−0.5, 0.5], 1 m/s), one sphere at its
// tool: r = 0.1, m = 0.05; one body sphere at x = 0.5: r = 0.1, m = 0.05. Gap 0.3 − q,
// β = (0.3 − q)/0.1, J_c = (1, 0, 0).
config::ControlModel oneSliderModel(config::ControllerMode mode) {
  kin::ChainJoint joint;
  joint.name = "slide";
  joint.type = kin::JointType::Prismatic;
  joint.axis = Eigen::Vector3d::UnitX();
  joint.lower = -0.5;
  joint.upper = 0.5;
  joint.max_velocity = 1.0;
  joint.link = "slider";
  config::ArmModel arm;
  arm.name = "arm";
  arm.chain = kin::Chain("base", Eigen::Isometry3d::Identity(), {joint}, "slider", Eigen::Isometry3d::Identity());
  config::ControlSphere sphere;
  sphere.link = "slider";
  sphere.frame = 1;
  sphere.radius = 0.1;
  sphere.margin = 0.05;
  arm.spheres.push_back(sphere);
  config::ControlModel model;
  model.robot_name = "one_slider";
  model.arms.push_back(arm);
  config::BodySphere wall;
  wall.link = "wall";
  wall.center = Eigen::Vector3d(0.5, 0, 0);
  wall.radius = 0.1;
  wall.margin = 0.05;
  model.body.push_back(wall);
  model.body_links.push_back({"wall", Eigen::Isometry3d::Identity()});
  model.controller.mode = mode;
  return model;
}

using test::linear;

TEST(OneArmRuntime, TheRightArmIsEmptyAndOnlyBodyPairsAreEvaluated) {
  const ControllerModel model(oneSliderModel(config::ControllerMode::Paper));
  EXPECT_EQ(model.armCount(), 1);
  EXPECT_EQ(model.dof(kLeft), 1);
  EXPECT_EQ(model.dof(kRight), 0);
  EXPECT_TRUE(model.arm(kRight).spheres.empty());
  EXPECT_EQ(model.pairCount(PairKind::Cross), 0);
  EXPECT_EQ(model.pairCount(PairKind::Body), 1);
  EXPECT_EQ(model.yieldArm(), kLeft);
  EXPECT_EQ(model.fallbackDirection(), Eigen::Vector3d::UnitZ());

  // The simulation's padded model (a placeholder second arm) is the same one-arm model.
  config::ControlModel padded = oneSliderModel(config::ControllerMode::Paper);
  config::padToTwoArms(padded);
  ASSERT_EQ(padded.arms.size(), 2u);
  EXPECT_TRUE(config::isPaddedOneArm(padded));
  const ControllerModel from_padded(padded);
  EXPECT_EQ(from_padded.armCount(), 1);
  EXPECT_EQ(from_padded.pairCount(), model.pairCount());

  Controller controller{ControllerModel(oneSliderModel(config::ControllerMode::Paper))};
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  EXPECT_EQ(input.arms[kRight].q.size(), 0);
  EXPECT_EQ(output.qdot[kRight].size(), 0);
  // A q for the empty arm is not its shape: invalid, zero command.
  input.arms[kRight].q = JointVector::Zero(1);
  EXPECT_EQ(controller.update(input, output), Status::InvalidInput);
  EXPECT_EQ(output.qdot[kLeft][0], 0.0);
}

TEST(OneArmRuntime, RepulsionFromTheBodyByHand) {
  Controller controller{ControllerModel(oneSliderModel(config::ControllerMode::Paper))};
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  const config::ControllerParameters& parameters = controller.model().parameters();
  // Gap 0.3 − 0.25 = 0.05: β = 0.5. At rest the command is the repulsion alone, away from
  // the wall (−x): q̇ = J⁺(−v) = −v/(1 + λ²).
  input.arms[kLeft].q[0] = 0.25;
  EXPECT_EQ(controller.update(input, output), Status::Repulsing);
  EXPECT_NEAR(output.diagnostics.beta_min, 0.5, 1e-12);
  const double v = repulsiveSpeed(0.5, parameters.v_max, parameters.alpha);
  EXPECT_NEAR(output.qdot[kLeft][0], -v / kDamped, 1e-12);
  EXPECT_EQ(output.qdot[kRight].size(), 0);
  // Out of the zone (β = 1.5): the plan alone, J⁺ẋ.
  input.arms[kLeft].q[0] = 0.15;
  input.arms[kLeft].twist = linear(0.2, 0, 0);
  EXPECT_EQ(controller.update(input, output), Status::Ok);
  EXPECT_NEAR(output.qdot[kLeft][0], 0.2 / kDamped, 1e-12);
}

TEST(OneArmRuntime, GuardHoldsTheClearanceAgainstTheBody) {
  config::ControlModel config_model = oneSliderModel(config::ControllerMode::Guarded);
  config_model.controller.guard_clearance = 0.01;
  Controller controller{ControllerModel(config_model)};
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  const double dt = controller.model().dt();
  double q = 0.0, smallest_gap = 1.0;
  for (int tick = 0; tick < 300; ++tick) {  // driven into the wall at full speed for 6 s
    input.arms[kLeft].q[0] = q;
    input.arms[kLeft].twist = linear(1.0, 0, 0);
    controller.update(input, output);
    q += dt * output.qdot[kLeft][0];
    smallest_gap = std::min(smallest_gap, 0.3 - q);
  }
  EXPECT_GE(smallest_gap, 0.01 - 1e-9);
  EXPECT_LT(smallest_gap, 0.02);  // and it gets there: the guard does not stop it far off
}

// A 7-DOF arm (the synthetic one, mounted at the origin, pointing +x) among body spheres
// placed at random around it; random configurations and plans, checked after one tick
// against the promise of guard.h (d' − c ≥ (1 − k)(d − c) for a pair above the clearance).
TEST(OneArmRuntime, GuardPromiseOnRandomTicksOfASevenDofArm) {
  config::ControlModel config_model;
  config_model.robot_name = "one_synthetic_arm";
  config_model.arms.push_back(test::makeSyntheticArm("arm", 0.0, 10));
  config_model.controller.mode = config::ControllerMode::Guarded;
  config_model.controller.guard_clearance = 0.01;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int b = 0; b < 6; ++b) {
    config::BodySphere sphere;
    sphere.link = "body" + std::to_string(b);
    sphere.center = Eigen::Vector3d(0.45 + 0.3 * unit(rng), 0.5 * unit(rng), 0.5 * unit(rng));
    sphere.radius = 0.08;
    sphere.margin = 0.025;
    config_model.body.push_back(sphere);
    config_model.body_links.push_back({sphere.link, Eigen::Isometry3d::Identity()});
  }
  Controller controller{ControllerModel(config_model)};
  const ControllerModel& model = controller.model();
  const ModelArm& arm = model.arm(kLeft);
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  const double dt = model.dt(), clearance = 0.01, gain = model.options().guard_gain;
  long near = 0, guarded = 0, broken = 0, crossed = 0;
  for (int tick = 0; tick < 20000; ++tick) {
    const JointVector q = test::randomConfiguration(arm, rng);
    input.arms[kLeft].q = q;
    for (int k = 0; k < 6; ++k) input.arms[kLeft].twist[k] = (k < 3 ? 2.5 : 6.0) * unit(rng);
    controller.update(input, output);
    ASSERT_EQ(output.qdot[kRight].size(), 0);
    guarded += output.diagnostics.guard_acted;
    const JointVector next = q + dt * output.qdot[kLeft];
    for (size_t s = 0; s < arm.spheres.size(); ++s)
      for (const ModelBodySphere& body : model.body()) {
        const double radii = arm.spheres[s].radius + body.radius;
        const double before = (test::sphereCenter(arm, q, static_cast<int>(s)) - body.center).norm() - radii;
        const double after = (test::sphereCenter(arm, next, static_cast<int>(s)) - body.center).norm() - radii;
        if (!(before > clearance)) continue;
        near += before < clearance + 0.05;
        broken += after - clearance < (1.0 - gain) * (before - clearance) - 1e-9;
        crossed += after < 0.0;
      }
  }
  EXPECT_GT(near, 1000) << "the test must bring spheres near the body";
  EXPECT_GT(guarded, 1000);
  EXPECT_EQ(broken, 0);
  EXPECT_EQ(crossed, 0);
}

// A redundant arm whose elbow sphere nears a body sphere moves its elbow in the null space
// (DESIGN 2.6c): the body is what a one-arm robot's elbow keeps away from.
TEST(OneArmRuntime, NullSpaceMovesTheElbowAwayFromTheBody) {
  config::ControlModel config_model;
  config_model.arms.push_back(test::makeSyntheticArm("arm", 0.0, 10));
  config_model.controller.mode = config::ControllerMode::Guarded;
  config_model.controller.nullspace = true;
  Controller probe{ControllerModel(config_model)};
  // Put a body sphere just beside an elbow sphere (frame 3) at q = 0.
  const ModelArm& arm = probe.model().arm(kLeft);
  int elbow = -1;
  for (size_t s = 0; s < arm.spheres.size(); ++s)
    if (arm.spheres[s].frame == 3) elbow = static_cast<int>(s);
  ASSERT_GE(elbow, 0);
  const Eigen::Vector3d center = test::sphereCenter(arm, JointVector::Zero(7), elbow);
  config::BodySphere sphere;
  sphere.link = "post";
  sphere.center = center + Eigen::Vector3d(0, 0.06 + 0.05 + 0.02, 0);  // 2 cm gap, sideways
  sphere.radius = 0.05;
  sphere.margin = 0.025;
  config_model.body.push_back(sphere);
  config_model.body_links.push_back({"post", Eigen::Isometry3d::Identity()});
  Controller controller{ControllerModel(config_model)};
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  input.arms[kLeft].twist = linear(0.05, 0, 0);
  controller.update(input, output);
  EXPECT_GT(output.diagnostics.arms[kLeft].nullspace_speed, 0.0);
}

TEST(OneArmRuntime, RejectsNoArmAndThreeArms) {
  config::ControlModel none = oneSliderModel(config::ControllerMode::Paper);
  none.arms.clear();
  EXPECT_THROW(ControllerModel{none}, Error);
  config::ControlModel three = test::makeTwoArmModel(4);
  three.arms.push_back(test::makeSyntheticArm("third", 0.9, 4));
  EXPECT_THROW(ControllerModel{three}, Error);
}

}  // namespace
}  // namespace sg::runtime
