// The guard's small QP (DESIGN 2.6a) against analytic solutions; its promise over whole
// ticks is guard_property_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sphereguard/runtime/controller.h"
#include "sphereguard/runtime/guard.h"
#include "runtime/test_models.h"

namespace sg::runtime {
namespace {

GuardProblem twoVariableProblem() {
  GuardProblem problem;
  problem.size = 2;
  problem.count = 1;
  problem.horizon = 0.02;
  problem.gain = 0.5;
  problem.rows.setZero(kMaxGuardPairs, 2);
  problem.rows.row(0) << 1.0, 1.0;
  problem.constraints[0].gap = 0.04;  // k·d/dt = 1: x₁ + x₂ ≥ −1
  problem.lower = BothArmsVector::Constant(2, -10.0);
  problem.upper = BothArmsVector::Constant(2, 10.0);
  problem.anchor = BothArmsVector::Zero(2);  // every vector of the problem has `size` entries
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

// The weighted metric (GuardProblem::inverse_weight): min (x − x₀)ᵀW(x − x₀) on the same
// half-space gives x = x₀ + λ·W⁻¹a with λ = (b − aᵀx₀)/(aᵀW⁻¹a). W⁻¹ = diag(1, 0.1):
// λ = 3/1.1, so the first variable takes ten times the second one's change.
TEST(RuntimeGuard, WeightsSendTheCorrectionToTheCheaperVariables) {
  GuardProblem problem = twoVariableProblem();
  problem.inverse_weight = BothArmsVector(2);
  problem.inverse_weight << 1.0, 0.1;
  BothArmsVector command(2);
  command << -3.0, -1.0;
  applyGuard(problem, command);
  const double lambda = 3.0 / 1.1;
  EXPECT_NEAR(command[0], -3.0 + lambda, 1e-8);
  EXPECT_NEAR(command[1], -1.0 + 0.1 * lambda, 1e-8);
  EXPECT_NEAR(command[0] + command[1], -1.0, 1e-8);  // on the constraint, as unweighted
  // The identity weight is the unweighted projection.
  problem.inverse_weight << 1.0, 1.0;
  command << -3.0, -1.0;
  applyGuard(problem, command);
  EXPECT_NEAR(command[0], -1.5, 1e-9);
  EXPECT_NEAR(command[1], 0.5, 1e-9);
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
  const double margin = guardCurvature(problem.constraints[0], command, problem.horizon);
  EXPECT_NEAR(margin, 0.5 * 0.0004 * (command[0] * command[0] + command[1] * command[1]), 1e-15);
  EXPECT_GE(0.02 + 0.02 * (command[0] + command[1]) - margin, 0.0);
}

// A pair at or inside the clearance (g ≤ 0) must open faster than curvature can close it:
// H·aᵀq̇ ≥ E(q̇), not only aᵀq̇ ≥ 0.
TEST(RuntimeGuard, TouchingPairGetsTheCurvatureTermToo) {
  GuardProblem problem = twoVariableProblem();
  problem.constraints[0].gap = -0.001;
  problem.constraints[0].offset_a = 0;
  problem.constraints[0].columns_a = 1;
  problem.constraints[0].reach_a = 1.0;
  problem.constraints[0].offset_b = 1;
  problem.constraints[0].columns_b = 1;
  problem.constraints[0].reach_b = 1.0;
  BothArmsVector command(2);
  command << 3.0, -3.0;  // first order: opens at 0 (x₁ + x₂ = 0), curvature closes it
  EXPECT_FALSE(guardSatisfied(problem, command));
  applyGuard(problem, command);
  EXPECT_TRUE(guardSatisfied(problem, command));
  const double rate = command[0] + command[1];
  EXPECT_GE(problem.horizon * rate, guardCurvature(problem.constraints[0], command, problem.horizon) - 1e-12);
  EXPECT_GT(rate, 0.0);
}

TEST(RuntimeGuard, AdmissibleScaleIsTheRootOfThePromise) {
  // k·g + s·H·r − s²·E = 0 at the returned s: g = 0.01, k = 0.5, H = 0.04, r = −1, E = 0.002.
  const double s = guardAdmissibleScale(0.5, 0.01, 0.04, -1.0, 0.002);
  EXPECT_NEAR(0.005 + s * 0.04 * -1.0 - s * s * 0.002, 0.0, 1e-10);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 1.0);
  EXPECT_EQ(guardAdmissibleScale(0.5, 0.01, 0.04, 0.1, 0.0), 1.0);   // already kept
  EXPECT_EQ(guardAdmissibleScale(0.5, -0.01, 0.04, -0.1, 0.0), 0.0);  // inside, closing: stop
  // Inside, opening at H·r = 0.004 against E = 0.008: s ≤ 0.5.
  EXPECT_NEAR(guardAdmissibleScale(0.5, -0.01, 0.04, 0.1, 0.008), 0.5, 1e-8);
}

}  // namespace
}  // namespace sg::runtime
