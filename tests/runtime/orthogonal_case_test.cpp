// The case the guard exists for (DESIGN 2.6a): the elbows swing sideways into each other
// (a roll of both arms about their mount axes) while the hands move ahead (upward). The
// paper's projection only rescales the planned twist, and with γ near π/2 it barely slows
// the roll (s stays near 1), so the sphere gap closes to zero; the guarded mode keeps it
// positive on the same run.
#include <gtest/gtest.h>

#include "sphereguard/runtime/controller.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

struct RunResult {
  double min_gap = 1e9;           // smallest left/right sphere gap over the run [m]
  double gamma_at_closest = 0;    // γ of the left arm at the closest repulsing tick
  int repulsing_ticks = 0;
  int collision_ticks = 0;
};

RunResult elbowsSwingIntoEachOther(config::ControllerMode mode) {
  const ControllerModel model(test::makeTwoArmModel(10, mode));
  Controller controller(model);
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  const double theta = 0.75;  // zig-zag bend: elbow off the roll axis, hand back on it
  const double roll = 1.2;    // elbows raised; the roll brings them down and inward
  input.arms[kLeft].q << roll, theta, 0, -2 * theta, 0, theta, 0;
  input.arms[kRight].q << -roll, -theta, 0, 2 * theta, 0, -theta, 0;  // mirror image
  input.arms[kLeft].twist << 0, 0, 0.2, -2.0, 0, 0;   // hand up at 0.2 m/s, roll about x at 2 rad/s
  input.arms[kRight].twist << 0, 0, 0.2, 2.0, 0, 0;
  RunResult result;
  double closest_beta = 1e9;
  for (int tick = 0; tick < 100; ++tick) {
    controller.update(input, output);
    result.collision_ticks += output.status == Status::PredictedCollision;
    if (output.status == Status::Repulsing) {
      ++result.repulsing_ticks;
      if (output.diagnostics.beta_min < closest_beta) {
        closest_beta = output.diagnostics.beta_min;
        result.gamma_at_closest = output.diagnostics.arms[kLeft].gamma;
      }
    }
    for (int a = 0; a < kArmCount; ++a)
      input.arms[static_cast<size_t>(a)].q += model.dt() * output.qdot[static_cast<size_t>(a)];
    const std::array<JointVector, 2> q = {input.arms[0].q, input.arms[1].q};
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) result.min_gap = std::min(result.min_gap, test::pairGap(model, {kLeft, i, kRight, j}, q));
  }
  return result;
}

TEST(RuntimeOrthogonalCase, PaperClosesTheGapGuardedDoesNot) {
  const RunResult paper = elbowsSwingIntoEachOther(config::ControllerMode::Paper);
  const RunResult guarded = elbowsSwingIntoEachOther(config::ControllerMode::Guarded);
  std::printf("orthogonal case: paper min gap %.5f m (γ at closest %.2f rad, %d collision ticks), guarded min gap %.5f m\n",
              paper.min_gap, paper.gamma_at_closest, paper.collision_ticks, guarded.min_gap);
  EXPECT_GT(paper.repulsing_ticks, 0);  // the paper's repulsion was active ...
  EXPECT_GT(paper.gamma_at_closest, 0.9);  // ... far from the plan's direction
  EXPECT_LT(paper.gamma_at_closest, 2.2);
  EXPECT_LE(paper.min_gap, 0.0);        // ... and could not stop the elbows
  EXPECT_GT(guarded.min_gap, 0.0);
  EXPECT_EQ(guarded.collision_ticks, 0);
}

}  // namespace
}  // namespace sg::runtime
