#include "runtime/guard.h"

#include <algorithm>
#include <cmath>

namespace sg::runtime {
namespace {

constexpr int kMaxSweeps = 100;
constexpr int kPasses = 2;
// The frozen quadratic term is inflated a little so that the solution, whose own E differs
// from the frozen one, usually passes the exact check without the final scaling.
constexpr double kMarginInflation = 1.1;
// For a pair already in contact, ḋ ≥ 0 is met with equality by the QP; a rounding-level
// negative rate (a picometre per tick) must not flip the final check into a full stop.
constexpr double kContactRateTolerance = 1e-12;

double rowDot(const GuardProblem& problem, int c, const BothArmsVector& x) {
  return problem.rows.row(c).head(problem.size).dot(x.head(problem.size).transpose());
}

// k·d + dt·aᵀq̇ − E(q̇) for a pair with a gap, dt·aᵀq̇ for a pair in contact; ≥ 0 is the promise.
double slack(const GuardProblem& problem, int c, const BothArmsVector& x) {
  const GuardConstraint& constraint = problem.constraints[static_cast<size_t>(c)];
  const double rate = problem.dt * rowDot(problem, c, x);
  if (!(constraint.gap > 0.0)) return rate + kContactRateTolerance;
  return problem.gain * constraint.gap + rate - guardMargin(constraint, x, problem.dt);
}

}  // namespace

double guardMargin(const GuardConstraint& c, const BothArmsVector& qdot, double dt) {
  const double travel_a = c.columns_a > 0 ? qdot.segment(c.offset_a, c.columns_a).lpNorm<1>() : 0.0;
  const double travel_b = c.columns_b > 0 ? qdot.segment(c.offset_b, c.columns_b).lpNorm<1>() : 0.0;
  return 0.5 * dt * dt * (c.reach_a * travel_a * travel_a + c.reach_b * travel_b * travel_b);
}

bool guardSatisfied(const GuardProblem& problem, const BothArmsVector& qdot) {
  for (int c = 0; c < problem.count; ++c)
    if (!(slack(problem, c, qdot) >= 0.0)) return false;
  return true;
}

GuardResult applyGuard(const GuardProblem& problem, BothArmsVector& command) {
  GuardResult result;
  const int n = problem.size;
  const BothArmsVector nominal = command.head(n).cwiseMax(problem.lower.head(n)).cwiseMin(problem.upper.head(n));
  BothArmsVector x = nominal;
  if (!guardSatisfied(problem, x)) {
    std::array<double, kMaxGuardPairs> lambda{};
    std::array<double, kMaxGuardPairs> bound{};
    std::array<double, kMaxGuardPairs> row_norm2{};
    for (int c = 0; c < problem.count; ++c) row_norm2[static_cast<size_t>(c)] = problem.rows.row(c).head(n).squaredNorm();
    BothArmsVector unclipped = nominal;
    for (int pass = 0; pass < kPasses; ++pass) {
      for (int c = 0; c < problem.count; ++c) {
        const GuardConstraint& constraint = problem.constraints[static_cast<size_t>(c)];
        bound[static_cast<size_t>(c)] =
            constraint.gap > 0.0
                ? (kMarginInflation * guardMargin(constraint, x, problem.dt) - problem.gain * constraint.gap) / problem.dt
                : 0.0;
      }
      for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
        ++result.sweeps;
        double largest_step = 0.0;
        for (int c = 0; c < problem.count; ++c) {
          const auto index = static_cast<size_t>(c);
          if (!(row_norm2[index] > 1e-18)) continue;  // the pair's gap does not depend on q̇
          const double violation = bound[index] - rowDot(problem, c, x);
          const double updated = std::max(0.0, lambda[index] + violation / row_norm2[index]);
          const double step = updated - lambda[index];
          if (step == 0.0) continue;
          lambda[index] = updated;
          unclipped.head(n) += step * problem.rows.row(c).head(n).transpose();
          x.head(n) = unclipped.head(n).cwiseMax(problem.lower.head(n)).cwiseMin(problem.upper.head(n));
          largest_step = std::max(largest_step, std::abs(step) * std::sqrt(row_norm2[index]));
        }
        if (largest_step < 1e-12) break;
      }
      if (guardSatisfied(problem, x)) break;
    }
    // Exact safety net: the largest c ∈ [0, 1] with k·d + c·g − c²·E ≥ 0 for every pair
    // (g = dt·aᵀq̇, E = E(q̇); E(c·q̇) = c²·E(q̇)). The left side is concave in c and
    // positive at c = 0, so the admissible c form an interval [0, c_max].
    double scale = 1.0;
    for (int c = 0; c < problem.count; ++c) {
      const GuardConstraint& constraint = problem.constraints[static_cast<size_t>(c)];
      const double g = problem.dt * rowDot(problem, c, x);
      if (!(constraint.gap > 0.0)) {
        if (g < -kContactRateTolerance) scale = 0.0;
        continue;
      }
      const double kd = problem.gain * constraint.gap;
      const double e = guardMargin(constraint, x, problem.dt);
      if (kd + g - e >= 0.0) continue;
      const double root = e > 0.0 ? (g + std::sqrt(g * g + 4.0 * e * kd)) / (2.0 * e) : -kd / g;
      scale = std::min(scale, root);
    }
    if (scale < 1.0) {
      // Just inside the root, so that rounding cannot land on the wrong side.
      scale = std::max(0.0, scale * (1.0 - 1e-9));
      x.head(n) *= scale;
      result.scale = scale;
    }
    result.acted = true;
  }
  command.head(n) = x.head(n);
  if (!command.head(n).allFinite()) {
    command.head(n).setZero();
    result.acted = true;
    result.scale = 0.0;
  }
  return result;
}

}  // namespace sg::runtime
