// Yielding (DESIGN 2.6b) on two sliders whose tools cross at the origin: with speed scaling
// alone they meet there and stop facing each other for good; with yielding one backs off
// along its own path, the other passes, and both arrive. The rules pick the arm they say.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sphereguard/runtime/controller.h"
#include "sphereguard/runtime/yielding.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

struct CrossingRun {
  std::array<double, 2> final_error{};
  std::array<double, 2> arrival{-1, -1};  // [s] first within 1 cm of the goal
  int first_yielder = -1;
  double first_yield_time = -1;
  int yield_ticks = 0;
  int yield_episodes = 0;                 // runs of consecutive yielding ticks
  double min_gap = 1e9;
  std::vector<double> trace;              // both joint positions per tick (determinism)
};

// Each arm's planner drives its tool to q = 0.8 (P-gain 1.5/s, at most 0.2 m/s), as a user's
// loop would; the controller's command is integrated exactly.
// `goal_offset` is added to the goal distances the arms report (when they report them).
CrossingRun runCrossing(const config::ControlModel& source, bool give_goal_distances = false,
                        std::array<double, 2> goal_offset = {0.0, 0.0}, RuntimeOptions options = {},
                        double goal = 0.8) {
  const ControllerModel model(source, options);
  Controller controller(model);
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  std::array<double, 2> q = {0.0, 0.0};
  CrossingRun run;
  bool yielded_last_tick = false;
  const double dt = model.dt();
  for (int tick = 0; tick < 1000; ++tick) {
    for (int a = 0; a < 2; ++a) {
      const double error = goal - q[static_cast<size_t>(a)];
      double speed = 1.5 * error;
      speed = std::clamp(speed, -0.2, 0.2);
      input.arms[static_cast<size_t>(a)].q[0] = q[static_cast<size_t>(a)];
      input.arms[static_cast<size_t>(a)].twist.setZero();
      input.arms[static_cast<size_t>(a)].twist[a == 0 ? 0 : 1] = speed;
      input.arms[static_cast<size_t>(a)].goal_distance =
          give_goal_distances ? std::abs(error) + goal_offset[static_cast<size_t>(a)]
                              : std::numeric_limits<double>::quiet_NaN();
      if (std::abs(error) < 0.01 && run.arrival[static_cast<size_t>(a)] < 0) run.arrival[static_cast<size_t>(a)] = tick * dt;
    }
    controller.update(input, output);
    if (output.diagnostics.yielding_arm >= 0 && !yielded_last_tick) ++run.yield_episodes;
    yielded_last_tick = output.diagnostics.yielding_arm >= 0;
    if (output.diagnostics.yielding_arm >= 0) {
      ++run.yield_ticks;
      if (run.first_yielder < 0) {
        run.first_yielder = output.diagnostics.yielding_arm;
        run.first_yield_time = tick * dt;
      }
    }
    for (int a = 0; a < 2; ++a) q[static_cast<size_t>(a)] += dt * output.qdot[static_cast<size_t>(a)][0];
    const double distance = std::hypot(q[0] - 0.4, q[1] - 0.4);
    run.min_gap = std::min(run.min_gap, distance - 0.1);
    run.trace.push_back(q[0]);
    run.trace.push_back(q[1]);
  }
  for (int a = 0; a < 2; ++a) run.final_error[static_cast<size_t>(a)] = std::abs(goal - q[static_cast<size_t>(a)]);
  return run;
}

TEST(RuntimeYielding, CrossingArmsDeadlockWithoutItAndPassWithIt) {
  config::ControlModel without = test::makeCrossingSlidersModel();
  without.controller.yielding = false;
  const CrossingRun stuck = runCrossing(without);
  const CrossingRun passed = runCrossing(test::makeCrossingSlidersModel());
  std::printf("crossing sliders: without yielding final errors %.3f / %.3f m; with yielding %.3f / %.3f m, arrivals "
              "%.2f / %.2f s, arm %d yielded first at %.2f s (%d ticks), min gap %.4f m\n",
              stuck.final_error[0], stuck.final_error[1], passed.final_error[0], passed.final_error[1],
              passed.arrival[0], passed.arrival[1], passed.first_yielder, passed.first_yield_time, passed.yield_ticks,
              passed.min_gap);
  EXPECT_GT(std::max(stuck.final_error[0], stuck.final_error[1]), 0.2);  // a true deadlock
  EXPECT_EQ(stuck.yield_ticks, 0);
  EXPECT_LT(passed.final_error[0], 0.01);
  EXPECT_LT(passed.final_error[1], 0.01);
  EXPECT_GT(passed.yield_ticks, 0);
  // It waits the configured block time (1 s) before yielding, not less.
  EXPECT_GE(passed.first_yield_time, 1.0);
  // The guard's clearance holds throughout (sphere gap ≥ 1 cm).
  EXPECT_GE(passed.min_gap, 0.01 - 1e-9);
  // Deterministic.
  EXPECT_EQ(runCrossing(test::makeCrossingSlidersModel()).trace, passed.trace);
}

// Both tools sent to the crossing point itself: no order gets both there, and yielding cannot
// help. Each arm yields once (RuntimeOptions::yield_episodes = 2), then the arms hold; without
// the limit a fresh episode starts every block time, each a back-and-forth of both arms.
TEST(RuntimeYielding, AConflictYieldingCannotSolveStopsAfterTheEpisodesItMayUse) {
  const CrossingRun limited = runCrossing(test::makeCrossingSlidersModel(), false, {0.0, 0.0}, RuntimeOptions{}, 0.4);
  RuntimeOptions unlimited_options;
  unlimited_options.yield_episodes = 0;
  const CrossingRun unlimited = runCrossing(test::makeCrossingSlidersModel(), false, {0.0, 0.0}, unlimited_options, 0.4);
  std::printf("same crossing point: %d yield episodes with the limit, %d without\n", limited.yield_episodes,
              unlimited.yield_episodes);
  EXPECT_GE(limited.yield_episodes, 1);
  EXPECT_LE(limited.yield_episodes, 2);
  EXPECT_GT(unlimited.yield_episodes, 2);
  EXPECT_GE(limited.min_gap, 0.01 - 1e-9);
  // A conflict that yielding does solve is not cut short: the crossing still passes.
  const CrossingRun passed = runCrossing(test::makeCrossingSlidersModel());
  EXPECT_LT(std::max(passed.final_error[0], passed.final_error[1]), 0.01);
}

TEST(RuntimeYielding, RulesPickTheArmTheySay) {
  for (const char* arm : {"left", "right"}) {
    config::ControlModel source = test::makeCrossingSlidersModel();
    source.controller.yield_rule = config::YieldRule::Priority;
    source.controller.yield_arm = arm;
    const CrossingRun run = runCrossing(source);
    EXPECT_EQ(run.first_yielder, std::string(arm) == "left" ? kLeft : kRight) << arm;
    EXPECT_LT(std::max(run.final_error[0], run.final_error[1]), 0.01) << arm;
  }
  // The arm that reports being nearer its target yields; without goal distances the rule
  // falls back to the fixed arm.
  config::ControlModel nearer = test::makeCrossingSlidersModel();
  nearer.controller.yield_rule = config::YieldRule::NearerTarget;
  nearer.controller.yield_arm = "left";
  EXPECT_EQ(runCrossing(nearer, true, {0.0, -0.05}).first_yielder, kRight);
  EXPECT_EQ(runCrossing(nearer, true, {-0.05, 0.0}).first_yielder, kLeft);
  EXPECT_EQ(runCrossing(nearer, false).first_yielder, kLeft);
  nearer.controller.yield_arm = "right";
  EXPECT_EQ(runCrossing(nearer, false).first_yielder, kRight);
}

// The guard or the repulsion can carry a retreating arm past a point of its recorded path
// without it coming within reach of it; the retreat must then go on backwards, not turn back
// to that point (which made the yielder of the demo's crossings advance and retreat by turns).
TEST(RuntimeYielding, RetreatGoesOnPastPointsItWasCarriedBeyond) {
  const ControllerModel model(test::makeCrossingSlidersModel());
  Workspace workspace(model);
  Input input;
  Output output;
  for (int a = 0; a < kArmCount; ++a) {
    input.arms[static_cast<size_t>(a)].q = JointVector::Zero(1);
    input.arms[static_cast<size_t>(a)].twist.setZero();
  }
  input.arms[kLeft].q[0] = 0.35;
  update(model, workspace, input, output);  // this tick's kinematics
  ArmMemory& memory = workspace.memory[kLeft];
  memory.path_first = 0;
  memory.path_size = 0;
  for (int k = 0; k <= 5; ++k) {  // recorded on the way out: 0, 0.1, ..., 0.5 (newest)
    memory.path(0, k) = 0.1 * k;
    ++memory.path_size;
  }
  workspace.yield.phase = YieldPhase::Retreat;
  JointVector qdot;
  retreatVelocity(model, workspace, kLeft, input.arms[kLeft].q, qdot);
  ASSERT_EQ(qdot.size(), 1);
  EXPECT_LT(qdot[0], 0.0) << "the retreat heads back out to a point it has passed";
  EXPECT_EQ(memory.path_size, 4);  // 0.5 and 0.4 passed; 0.3 is next
  // An arm short of the newest point still heads for it.
  input.arms[kLeft].q[0] = 0.25;
  retreatVelocity(model, workspace, kLeft, input.arms[kLeft].q, qdot);
  EXPECT_LT(qdot[0], 0.0);
  EXPECT_EQ(memory.path_size, 3);  // 0.3 passed as well (0.25 is beyond it, toward 0.2)
}

// The guard and the repulsion carry a retreating arm off its recorded path, away from the
// other arm. The retreat then goes on parallel to the path (from the newest remaining point
// to the one before it) at the retreat speed, and does not steer back toward the path, which
// would lead it back toward what pushed it away. Only the path's start is headed for itself.
TEST(RuntimeYielding, RetreatFollowsThePathDirectionWhenCarriedOffIt) {
  const ControllerModel model(test::makeTwoArmModel(4));
  Workspace workspace(model);
  Input input;
  Output output;
  std::mt19937_64 rng(5);
  for (int a = 0; a < kArmCount; ++a) {
    input.arms[static_cast<size_t>(a)].q = test::randomConfiguration(model.arm(a), rng);
    input.arms[static_cast<size_t>(a)].twist.setZero();
  }
  const int dof = model.dof(kLeft);
  JointVector start = JointVector::Zero(dof), along = JointVector::Zero(dof), off = JointVector::Zero(dof);
  start << 0.1, 0.5, -0.2, -1.2, 0.3, 0.8, 0.0;
  along << 0.02, -0.01, 0.015, 0.0, 0.0, 0.0, 0.0;  // path direction (joints 1-3)
  off[3] = 0.05;                                       // carried off it (joint 4)
  ArmMemory& memory = workspace.memory[kLeft];
  memory.path_first = 0;
  memory.path_size = 0;
  for (int k = 0; k <= 5; ++k) {  // recorded on the way out: start + k·along (5: newest)
    memory.path.col(k).head(dof) = start + k * along;
    ++memory.path_size;
  }
  // Between the two newest points on the way back, and off the path.
  input.arms[kLeft].q = start + 4.7 * along + off;
  update(model, workspace, input, output);  // this tick's kinematics and Jacobians
  memory.path_size = 6;
  workspace.yield.phase = YieldPhase::Retreat;
  JointVector qdot;
  retreatVelocity(model, workspace, kLeft, input.arms[kLeft].q, qdot);
  ASSERT_EQ(qdot.size(), dof);
  EXPECT_EQ(memory.path_size, 5);  // the newest point passed (beyond it along the path)
  EXPECT_NEAR(qdot.dot(off), 0.0, 1e-12) << "the retreat steers back onto the path";
  EXPECT_LT(qdot.dot(along), 0.0);
  const double tool_speed = (workspace.arms[kLeft].tip_jacobian.topRows<3>() * qdot).norm();
  EXPECT_NEAR(tool_speed, model.parameters().yield_speed, 1e-9);
  // Only the path's start left: the arm heads for that point itself.
  memory.path_size = 1;
  input.arms[kLeft].q = start + 0.5 * along + off;
  retreatVelocity(model, workspace, kLeft, input.arms[kLeft].q, qdot);
  const JointVector toward = start - input.arms[kLeft].q;
  EXPECT_NEAR(qdot.normalized().dot(toward.normalized()), 1.0, 1e-12);
}

// While one arm yields, the guard's correction goes to the yielder first
// (RuntimeOptions::passer_guard_share): the passing arm keeps most of its command, the
// yielder moves out of its way. The sliders 0.14 m apart, the left one driven at the
// crossing point at 1 m/s, the right one yielding (holding, no path to retrace).
TEST(RuntimeYielding, GuardCorrectsTheYielderBeforeThePasser) {
  auto correction = [](double share) {
    RuntimeOptions options;
    options.passer_guard_share = share;
    const ControllerModel model(test::makeCrossingSlidersModel(), options);
    Workspace workspace(model);
    Input input;
    Output output;
    for (int a = 0; a < kArmCount; ++a) {
      input.arms[static_cast<size_t>(a)].q = JointVector::Constant(1, 0.3);
      input.arms[static_cast<size_t>(a)].twist.setZero();
    }
    input.arms[kLeft].twist[0] = 1.0;
    workspace.yield.phase = YieldPhase::Retreat;
    workspace.yield.yielder = kRight;
    update(model, workspace, input, output);
    EXPECT_EQ(output.diagnostics.yielding_arm, kRight);
    EXPECT_TRUE(output.diagnostics.guard_acted);
    return workspace.guard_correction;
  };
  const BothArmsVector alike = correction(1.0), weighted = correction(0.1);
  ASSERT_EQ(weighted.size(), 2);
  EXPECT_LT(alike[0], -0.05);  // both slowed or pushed back
  EXPECT_LT(alike[1], -0.05);
  EXPECT_LT(std::abs(weighted[0]), 0.2 * std::abs(alike[0])) << "the passer still takes the correction";
  EXPECT_LT(weighted[1], alike[1]);  // the yielder moves away faster instead
}

TEST(RuntimeYielding, ResetForgetsThePath) {
  const ControllerModel model(test::makeCrossingSlidersModel());
  Controller controller(model);
  Input input = controller.makeInput();
  Output output = controller.makeOutput();
  for (int tick = 0; tick < 20; ++tick) {
    input.arms[kLeft].q[0] = 0.01 * tick;
    input.arms[kLeft].twist[0] = 0.2;
    controller.update(input, output);
  }
  EXPECT_GT(controller.workspace().memory[kLeft].path_size, 10);
  controller.reset();
  EXPECT_EQ(controller.workspace().memory[kLeft].path_size, 0);
  EXPECT_EQ(controller.workspace().yield.phase, YieldPhase::Free);
  // A jump no command could make also forgets the path.
  for (int tick = 0; tick < 20; ++tick) {
    input.arms[kLeft].q[0] = 0.01 * tick;
    controller.update(input, output);
  }
  input.arms[kLeft].q[0] = 0.7;
  controller.update(input, output);
  EXPECT_EQ(controller.workspace().memory[kLeft].path_size, 1);
}

}  // namespace
}  // namespace sg::runtime
