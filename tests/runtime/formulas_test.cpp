// Each formula of DESIGN.md 2.3-2.6 against values computed by hand.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "sphereguard/runtime/formulas.h"
#include "sphereguard/runtime/joint_limits.h"

namespace sg::runtime {
namespace {

TEST(RuntimeFormulas, SensitivityIndexOfTwoKnownSpheres) {
  // Centers 0.5 m apart, radii 0.1 + 0.15, margins 0.05 + 0.075: (0.5 − 0.25) / 0.125 = 2.
  EXPECT_NEAR(sensitivityIndex({0, 0, 0}, {0.3, 0.4, 0}, 0.1, 0.15, 0.05, 0.075), 2.0, 1e-12);
  // Touching geometric spheres: β = 0; influence spheres just touching: β = 1.
  EXPECT_NEAR(sensitivityIndex({0, 0, 0}, {0, 0, 0.25}, 0.1, 0.15, 0.05, 0.075), 0.0, 1e-12);
  EXPECT_NEAR(sensitivityIndex({0, 0, 0}, {0, 0, 0.375}, 0.1, 0.15, 0.05, 0.075), 1.0, 1e-12);
  // Overlapping geometry: negative; symmetric in i, j.
  EXPECT_NEAR(sensitivityIndex({1, 0, 0}, {1.2, 0, 0}, 0.1, 0.15, 0.05, 0.075), -0.4, 1e-12);
  EXPECT_NEAR(sensitivityIndex({1.2, 0, 0}, {1, 0, 0}, 0.15, 0.1, 0.075, 0.05), -0.4, 1e-12);
}

TEST(RuntimeFormulas, SigmoidAtZeroHalfAndOne) {
  const double v_max = 0.25, alpha = 6.0;
  EXPECT_NEAR(repulsiveSpeed(0.0, v_max, alpha), v_max / (1 + std::exp(-alpha)), 1e-15);
  EXPECT_NEAR(repulsiveSpeed(0.0, v_max, alpha), 0.24938, 1e-5);
  EXPECT_NEAR(repulsiveSpeed(0.5, v_max, alpha), v_max / 2, 1e-15);
  // β = 1 is outside the open interval β < 1: exactly zero, and so is everything beyond.
  EXPECT_EQ(repulsiveSpeed(1.0, v_max, alpha), 0.0);
  EXPECT_EQ(repulsiveSpeed(1.5, v_max, alpha), 0.0);
  // Just below 1 it approaches V_max/(1+e^α) (≈ 6.2e-4 for α = 6).
  EXPECT_NEAR(repulsiveSpeed(1.0 - 1e-12, v_max, alpha), v_max / (1 + std::exp(alpha)), 1e-12);
  EXPECT_NEAR(v_max / (1 + std::exp(alpha)), 6.1807e-4, 1e-7);
  // Monotone decreasing inside the zone.
  EXPECT_GT(repulsiveSpeed(0.2, v_max, alpha), repulsiveSpeed(0.3, v_max, alpha));
  // Other α and V_max: the same three values.
  EXPECT_NEAR(repulsiveSpeed(0.5, 1.0, 2.0), 0.5, 1e-15);
  EXPECT_NEAR(repulsiveSpeed(0.0, 1.0, 2.0), 1 / (1 + std::exp(-2.0)), 1e-15);
}

TEST(RuntimeFormulas, DirectionPointsFromJToI) {
  const Eigen::Vector3d u = repulsionDirection({0, 0.3, 0}, {0, -0.1, 0}, Eigen::Vector3d::UnitX());
  EXPECT_NEAR((u - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-15);
  // Coincident centers: the fallback, never NaN.
  const Eigen::Vector3d fallback = repulsionDirection({1, 1, 1}, {1, 1, 1}, Eigen::Vector3d::UnitY());
  EXPECT_EQ(fallback, Eigen::Vector3d::UnitY());
}

TEST(RuntimeFormulas, ProjectionScaleForGammaZeroHalfPiPi) {
  const Eigen::Vector3d plan(0.2, 0, 0);  // ‖v_o‖ = 0.2
  // γ = 0: repulsion along the plan, s = 1 + 0.1/0.2 = 1.5.
  EXPECT_NEAR(projectionAngle({0.1, 0, 0}, plan), 0.0, 1e-12);
  EXPECT_NEAR(projectionScale({0.1, 0, 0}, plan), 1.5, 1e-15);
  // γ = π/2: orthogonal, s = 1 (the paper's blind spot).
  EXPECT_NEAR(projectionAngle({0, 0.1, 0}, plan), M_PI / 2, 1e-12);
  EXPECT_NEAR(projectionScale({0, 0.1, 0}, plan), 1.0, 1e-15);
  // γ = π: against the plan, s = 1 − 0.5 = 0.5; a strong repulsion reverses (s < 0).
  EXPECT_NEAR(projectionAngle({-0.1, 0, 0}, plan), M_PI, 1e-12);
  EXPECT_NEAR(projectionScale({-0.1, 0, 0}, plan), 0.5, 1e-15);
  EXPECT_NEAR(projectionScale({-0.3, 0, 0}, plan), -0.5, 1e-15);
  // γ = π/3 with ‖ẋ_rep‖ = 0.2: s = 1 + 0.2·cos(π/3)/0.2 = 1.5.
  const Eigen::Vector3d oblique(0.2 * std::cos(M_PI / 3), 0.2 * std::sin(M_PI / 3), 0);
  EXPECT_NEAR(projectionAngle(oblique, plan), M_PI / 3, 1e-12);
  EXPECT_NEAR(projectionScale(oblique, plan), 1.5, 1e-12);
}

TEST(RuntimeFormulas, DampedLeastSquaresMatchesClosedForm) {
  // Independent: the dense formula Jᵀ(JJᵀ + λ²I)⁻¹y with a general inverse.
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxDof> jacobian(3, 5);
  jacobian << 0.1, -0.4, 0.3, 0.0, 0.2,  //
      0.5, 0.2, -0.1, 0.3, 0.0,          //
      -0.2, 0.1, 0.4, 0.1, 0.6;
  const Eigen::Vector3d y(0.3, -0.2, 0.1);
  GramFactor<3> llt;
  JointVector x;
  dampedLeastSquares<3>(jacobian, y, 0.05, llt, x);
  const Eigen::MatrixXd j = jacobian;
  const Eigen::VectorXd expected =
      j.transpose() * (j * j.transpose() + 0.0025 * Eigen::Matrix3d::Identity()).inverse() * y;
  ASSERT_EQ(x.size(), 5);
  EXPECT_NEAR((x - expected).norm(), 0.0, 1e-12);
  // A 1-column Jacobian [0 1 0]ᵀ: x = y_1 / (1 + λ²).
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxDof> column(3, 1);
  column << 0, 1, 0;
  dampedLeastSquares<3>(column, Eigen::Vector3d(5, 0.2, 7), 0.1, llt, x);
  EXPECT_NEAR(x[0], 0.2 / 1.01, 1e-15);
  // Six rows, seven columns (the tip Jacobian's shape), against the same dense formula.
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxDof> tip(6, 7);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 7; ++c) tip(r, c) = std::sin(1.0 + 3.0 * r + 0.7 * c * c);
  Twist twist;
  twist << 0.3, -0.1, 0.2, 0.5, 0.0, -0.4;
  GramFactor<6> tip_factor;
  dampedLeastSquares<6>(tip, twist, 0.02, tip_factor, x);
  const Eigen::MatrixXd t = tip;
  const Eigen::VectorXd tip_expected =
      t.transpose() * (t * t.transpose() + 0.0004 * Eigen::Matrix<double, 6, 6>::Identity()).inverse() * twist;
  EXPECT_NEAR((x - tip_expected).norm(), 0.0, 1e-10 * tip_expected.norm());
  // λ = 0 on a rank-deficient Jacobian (row 2 repeats row 1): finite, and the solution still
  // reproduces the components the rows can reach.
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxDof> repeated(3, 2);
  repeated << 1, 0,  //
      1, 0,          //
      0, 1;
  dampedLeastSquares<3>(repeated, Eigen::Vector3d(0.4, 0.4, -0.3), 0.0, llt, x);
  EXPECT_TRUE(x.allFinite());
  EXPECT_NEAR(x[1], -0.3, 1e-15);
  // Singular (all zero): x = 0, finite.
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxDof> zero = Eigen::MatrixXd::Zero(6, 7);
  GramFactor<6> llt6;
  dampedLeastSquares<6>(zero, Twist::Ones(), 0.05, llt6, x);
  EXPECT_TRUE(x.allFinite());
  EXPECT_EQ(x.norm(), 0.0);
}

TEST(RuntimeFormulas, VelocityLimitScalingKeepsDirection) {
  JointVector qdot(3), limit(3);
  qdot << 4.0, -1.0, 0.5;
  limit << 2.0, 2.0, 0.1;
  const JointVector before = qdot;
  // Joint 2 needs 0.1/0.5 = 0.2, joint 0 needs 0.5: the smallest wins.
  EXPECT_NEAR(scaleToVelocityLimits(qdot, limit), 0.2, 1e-15);
  EXPECT_NEAR((qdot - 0.2 * before).norm(), 0.0, 1e-15);
  EXPECT_LE(qdot.cwiseAbs().maxCoeff() - 2.0, 0.0);
  EXPECT_NEAR(std::abs(qdot[2]), 0.1, 1e-15);
  // Inside the limits: untouched.
  JointVector slow(3);
  slow << 0.1, 0.1, 0.05;
  EXPECT_EQ(scaleToVelocityLimits(slow, limit), 1.0);
  EXPECT_EQ(slow, (JointVector(3) << 0.1, 0.1, 0.05).finished());
}

TEST(RuntimeFormulas, PositionLimitsStopAtTheLimitWithinOneTick) {
  JointVector q(3), lower(3), upper(3), vmax(3), box_lower, box_upper;
  q << 0.99, 0.0, -1.005;  // near the upper limit, centered, slightly beyond the lower limit
  lower << -1, -1, -1;
  upper << 1, 1, 1;
  vmax << 2, 2, 2;
  const JointVector at_rest = JointVector::Zero(3);
  const JointVector unlimited = JointVector::Constant(3, std::numeric_limits<double>::infinity());
  velocityBox(q, at_rest, lower, upper, vmax, unlimited, 0.02, box_lower, box_upper);
  EXPECT_NEAR(box_upper[0], 0.5, 1e-12);  // (1 − 0.99)/0.02
  EXPECT_NEAR(box_lower[0], -2.0, 1e-12);
  EXPECT_NEAR(box_upper[1], 2.0, 1e-12);
  EXPECT_NEAR(box_lower[1], -2.0, 1e-12);
  EXPECT_EQ(box_lower[2], 0.0);  // beyond the limit: may stop, is not pushed further out
  EXPECT_NEAR(box_upper[2], 2.0, 1e-12);
  JointVector qdot(3);
  qdot << 1.5, -1.0, -1.0;
  clampToBox(qdot, box_lower, box_upper);
  EXPECT_NEAR(qdot[0], 0.5, 1e-12);
  EXPECT_NEAR(qdot[1], -1.0, 1e-12);
  EXPECT_EQ(qdot[2], 0.0);
  EXPECT_LE(q[0] + qdot[0] * 0.02, 1.0 + 1e-12);
}

TEST(RuntimeFormulas, AccelerationLimitsBoundTheBoxAroundThePreviousCommand) {
  // One joint far from its limits: the box is q̇_prev ± a·dt inside ±v_max.
  JointVector q(3), previous(3), lower(3), upper(3), vmax(3), amax(3), box_lower, box_upper;
  q << 0.0, 0.9, 0.0;
  previous << 1.0, 0.5, -1.95;
  lower << -3, -1, -3;
  upper << 3, 1, 3;
  vmax << 2, 2, 2;
  amax << 10, 10, 10;
  velocityBox(q, previous, lower, upper, vmax, amax, 0.02, box_lower, box_upper);
  EXPECT_NEAR(box_lower[0], 0.8, 1e-12);  // 1 − 10·0.02
  EXPECT_NEAR(box_upper[0], 1.2, 1e-12);
  EXPECT_NEAR(box_lower[2], -2.0, 1e-12);  // the velocity limit cuts −1.95 − 0.2
  EXPECT_NEAR(box_upper[2], -1.75, 1e-12);
  // Joint 1, 0.1 rad below its limit: v·0.02 + v²/20 ≤ 0.1 gives v = 10(√(0.0004 + 0.02) − 0.02)
  // = 1.2283 rad/s, hand-computed; the acceleration box [0.3, 0.7] lies inside it.
  EXPECT_NEAR(stoppableSpeed(0.1, 10.0, 0.02), 10.0 * (std::sqrt(0.0204) - 0.02), 1e-12);
  EXPECT_NEAR(stoppableSpeed(0.1, 10.0, 0.02), 1.2283, 1e-4);
  EXPECT_NEAR(box_lower[1], 0.3, 1e-12);
  EXPECT_NEAR(box_upper[1], 0.7, 1e-12);
  // Unlimited acceleration: room/dt.
  EXPECT_NEAR(stoppableSpeed(0.1, std::numeric_limits<double>::infinity(), 0.02), 5.0, 1e-12);
  // 0.01 rad from the limit and moving toward it at 1 rad/s: it cannot stop there any more;
  // the acceleration box wins (its nearest point, 1 − 0.2).
  q[1] = 0.99;
  previous[1] = 1.0;
  velocityBox(q, previous, lower, upper, vmax, amax, 0.02, box_lower, box_upper);
  EXPECT_NEAR(box_lower[1], 0.8, 1e-12);
  EXPECT_NEAR(box_upper[1], 0.8, 1e-12);
}

TEST(RuntimeFormulas, ProportionalBrakingReachesZeroTogether) {
  JointVector previous(2), amax(2), command;
  previous << 1.0, -0.5;
  amax << 10.0, 2.0;
  // Joint 0 needs 0.1 s, joint 1 0.25 s: T = 0.25 s.
  EXPECT_NEAR(proportionalStopTime(previous, amax), 0.25, 1e-15);
  brakingCommand(previous, 0.25, 0.02, command);
  EXPECT_NEAR(command[0], 0.92, 1e-12);   // 1·(1 − 0.02/0.25)
  EXPECT_NEAR(command[1], -0.46, 1e-12);  // each joint decelerates at |q̇|/T ≤ its limit
  EXPECT_LE(std::abs(command[0] - previous[0]) / 0.02, amax[0] + 1e-12);
  EXPECT_LE(std::abs(command[1] - previous[1]) / 0.02, amax[1] + 1e-12);
  brakingCommand(previous, 0.015, 0.02, command);  // stops within the tick
  EXPECT_EQ(command.norm(), 0.0);
}

}  // namespace
}  // namespace sg::runtime

// The Gram inverse against a dense inverse, over condition numbers from 1 to 1e8: the
// closed forms (cofactors, Schur complement) where they are accurate, the factorization
// elsewhere. Its error must stay within rounding of the condition number: cofactors alone on
// the ill-conditioned matrices miss this by orders of magnitude.
template <int Rows>
void checkGramInverseAccuracy() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  for (const double condition : {1.0, 3.0, 1e2, 1e4, 5e4, 1e6, 1e8}) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::Matrix<double, Rows, Rows> random;
      for (int r = 0; r < Rows; ++r)
        for (int c = 0; c < Rows; ++c) random(r, c) = normal(rng);
      const Eigen::HouseholderQR<Eigen::Matrix<double, Rows, Rows>> qr(random);
      const Eigen::Matrix<double, Rows, Rows> q = qr.householderQ();
      Eigen::Matrix<double, Rows, 1> eigenvalues;
      for (int i = 0; i < Rows; ++i) eigenvalues[i] = std::pow(condition, -double(i) / (Rows - 1));
      const Eigen::Matrix<double, Rows, Rows> gram = q * eigenvalues.asDiagonal() * q.transpose();
      sg::runtime::GramFactor<Rows> factor;
      factor.compute(gram);
      const Eigen::Matrix<double, Rows, Rows> expected = q * eigenvalues.cwiseInverse().asDiagonal() * q.transpose();
      const double error = (factor.inverse - expected).norm() / expected.norm();
      EXPECT_LT(error, 1e-13 * condition + 1e-14) << Rows << " rows, condition " << condition << ", trial " << trial;
    }
  }
}

TEST(RuntimeFormulas, GramInverseIsAccurateAtEveryConditionNumber) {
  checkGramInverseAccuracy<3>();
  checkGramInverseAccuracy<6>();
}
