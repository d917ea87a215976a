// The guard (DESIGN 2.6a): its small QP against analytic solutions, and its promise — no
// guarded pair's gap reaches zero within the next tick — over many random configurations
// near contact, checked by integrating q ← q + q̇·dt and recomputing the distances exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "runtime/controller.h"
#include "runtime/guard.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

GuardProblem twoVariableProblem() {
  GuardProblem problem;
  problem.size = 2;
  problem.count = 1;
  problem.dt = 0.02;
  problem.gain = 0.5;
  problem.rows.setZero(kMaxGuardPairs, 2);
  problem.rows.row(0) << 1.0, 1.0;
  problem.constraints[0].gap = 0.04;  // k·d/dt = 1: x₁ + x₂ ≥ −1
  problem.lower = BothArmsVector::Constant(2, -10.0);
  problem.upper = BothArmsVector::Constant(2, 10.0);
  return problem;
}

TEST(RuntimeGuard, ProjectsOntoTheHalfSpace) {
  const GuardProblem problem = twoVariableProblem();
  BothArmsVector command(2);
  command << -3.0, -1.0;
  const GuardResult result = applyGuard(problem, command);
  EXPECT_TRUE(result.acted);
  EXPECT_EQ(result.scale, 1.0);
  EXPECT_NEAR(command[0], -1.5, 1e-9);  // x₀ + (b − aᵀx₀)/‖a‖²·a
  EXPECT_NEAR(command[1], 0.5, 1e-9);
  // Already feasible: untouched.
  command << 0.3, -0.2;
  EXPECT_FALSE(applyGuard(problem, command).acted);
  EXPECT_EQ(command[0], 0.3);
}

TEST(RuntimeGuard, RespectsTheVelocityBox) {
  GuardProblem problem = twoVariableProblem();
  problem.upper[1] = 0.2;
  BothArmsVector command(2);
  command << -3.0, -1.0;
  applyGuard(problem, command);
  // KKT with x₂ at its bound: x = (−1.2, 0.2).
  EXPECT_NEAR(command[0], -1.2, 1e-8);
  EXPECT_NEAR(command[1], 0.2, 1e-8);
  // A box that makes the constraint unreachable: the command is scaled toward zero.
  problem.lower << -10.0, -10.0;
  problem.upper << -2.0, -2.0;  // (zero outside the box only in this artificial case)
  command << -3.0, -3.0;
  const GuardResult result = applyGuard(problem, command);
  EXPECT_LT(result.scale, 1.0);
  EXPECT_GE(0.5 * 0.04 + 0.02 * (command[0] + command[1]), -1e-15);
}

TEST(RuntimeGuard, SecondOrderMarginIsIncluded) {
  GuardProblem problem = twoVariableProblem();
  problem.constraints[0].offset_a = 0;
  problem.constraints[0].columns_a = 1;
  problem.constraints[0].reach_a = 1.0;
  problem.constraints[0].offset_b = 1;
  problem.constraints[0].columns_b = 1;
  problem.constraints[0].reach_b = 1.0;
  BothArmsVector command(2);
  command << -3.0, -1.0;
  applyGuard(problem, command);
  EXPECT_TRUE(guardSatisfied(problem, command));
  const double margin = guardMargin(problem.constraints[0], command, problem.dt);
  EXPECT_NEAR(margin, 0.5 * 0.0004 * (command[0] * command[0] + command[1] * command[1]), 1e-15);
  EXPECT_GE(0.02 + 0.02 * (command[0] + command[1]) - margin, 0.0);
}

struct Trial {
  int guarded_pairs = 0;
  int paper_violations = 0;  // pairs the unguarded command would have brought below (1 − k)·d
  int paper_contacts = 0;    // ... or to d ≤ 0
  int stops = 0;
};

// One tick from random configurations near contact with random (often aggressive) plans.
TEST(RuntimeGuard, NoGuardedGapReachesZeroWithinATick) {
  const ControllerModel guarded_model(test::makeTwoArmModel(10, config::ControllerMode::Guarded));
  const ControllerModel paper_model(test::makeTwoArmModel(10, config::ControllerMode::Paper));
  Controller guarded(guarded_model), paper(paper_model);
  Input input = guarded.makeInput();
  Output out = guarded.makeOutput(), paper_out = paper.makeOutput();
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double dt = guarded_model.dt();
  const double k = guarded_model.options().guard_gain;
  Trial totals;
  int cases = 0;
  double worst_ratio = 1e9;  // min over guarded pairs of d_next / d
  for (int attempt = 0; attempt < 300000 && cases < 5000; ++attempt) {
    for (int a = 0; a < kArmCount; ++a) {
      input.arms[static_cast<size_t>(a)].q = test::randomConfiguration(guarded_model.arm(a), rng);
      for (int c = 0; c < 3; ++c) input.arms[static_cast<size_t>(a)].twist[c] = 2.5 * unit(rng);
      for (int c = 3; c < 6; ++c) input.arms[static_cast<size_t>(a)].twist[c] = 6.0 * unit(rng);
    }
    guarded.update(input, out);
    if (out.diagnostics.guard_pair_count == 0 || out.status == Status::PredictedCollision) continue;
    paper.update(input, paper_out);
    ++cases;
    std::array<JointVector, 2> next, paper_next;
    for (int a = 0; a < 2; ++a) {
      next[static_cast<size_t>(a)] = input.arms[static_cast<size_t>(a)].q + dt * out.qdot[static_cast<size_t>(a)];
      paper_next[static_cast<size_t>(a)] =
          input.arms[static_cast<size_t>(a)].q + dt * paper_out.qdot[static_cast<size_t>(a)];
      // The command stays within the velocity limits.
      EXPECT_LE((out.qdot[static_cast<size_t>(a)].cwiseAbs() - guarded_model.arm(a).max_velocity).maxCoeff(), 1e-12);
    }
    totals.stops += out.status == Status::Stopped;
    for (int c = 0; c < out.diagnostics.guard_pair_count; ++c) {
      const SpherePair& pair = out.diagnostics.guard_pairs[static_cast<size_t>(c)];
      const double gap = out.diagnostics.guard_gaps[static_cast<size_t>(c)];
      ASSERT_GT(gap, 0.0);
      const double gap_next = test::pairGap(guarded_model, pair, next);
      ++totals.guarded_pairs;
      EXPECT_GT(gap_next, 0.0) << "pair " << pair.arm_a << ":" << pair.sphere_a << " " << pair.arm_b << ":"
                               << pair.sphere_b << " gap " << gap;
      EXPECT_GE(gap_next, (1 - k) * gap * (1 - 1e-9));
      worst_ratio = std::min(worst_ratio, gap_next / gap);
      const double paper_gap = test::pairGap(guarded_model, pair, paper_next);
      totals.paper_violations += paper_gap < (1 - k) * gap;
      totals.paper_contacts += paper_gap <= 0.0;
    }
  }
  std::printf("guard: %d cases, %d guarded pairs, worst d_next/d = %.4f (bound %.2f); paper command: %d pairs "
              "below the bound, %d reached contact; %d stops\n",
              cases, totals.guarded_pairs, worst_ratio, 1 - k, totals.paper_violations, totals.paper_contacts,
              totals.stops);
  EXPECT_GE(cases, 3000);
  // The test is only meaningful if the unguarded command would often have broken the promise.
  EXPECT_GT(totals.paper_violations, 100);
  EXPECT_GT(totals.paper_contacts, 10);
}

}  // namespace
}  // namespace sg::runtime
