#include "sphereguard/runtime/guard.h"

#include <algorithm>
#include <cmath>

namespace sg::runtime {
namespace {

constexpr int kMaxSweeps = 100;
constexpr int kPasses = 2;
// The frozen quadratic term is inflated a little so that the solution, whose own E differs
// from the frozen one, usually passes the exact check without the final scaling.
constexpr double kCurvatureInflation = 1.1;
// For a pair at or inside its clearance the QP meets H·aᵀq̇ ≥ E with equality; a
// rounding-level shortfall (a picometre over the horizon) must not flip the final check
// into a full stop.
constexpr double kContactTolerance = 1e-12;

double rowDot(const GuardProblem& problem, int c, const BothArmsVector& x) {
  return problem.rows.row(c).head(problem.size).dot(x.head(problem.size).transpose());
}

double constraintSlack(const GuardProblem& problem, int c, const BothArmsVector& x) {
  const GuardConstraint& constraint = problem.constraints[static_cast<size_t>(c)];
  return guardSlack(problem.gain, constraint.gap, problem.horizon, rowDot(problem, c, x),
                    guardCurvature(constraint, x, problem.horizon));
}

}  // namespace

double guardCurvature(const GuardConstraint& c, const BothArmsVector& qdot, double horizon) {
  const double travel_a = c.columns_a > 0 ? qdot.segment(c.offset_a, c.columns_a).lpNorm<1>() : 0.0;
  const double travel_b = c.columns_b > 0 ? qdot.segment(c.offset_b, c.columns_b).lpNorm<1>() : 0.0;
  return 0.5 * horizon * horizon * (c.reach_a * travel_a * travel_a + c.reach_b * travel_b * travel_b);
}

double guardSlack(double gain, double gap, double horizon, double rate, double curvature) {
  if (!(gap > 0.0)) return horizon * rate - curvature + kContactTolerance;
  return gain * gap + horizon * rate - curvature;
}

double guardAdmissibleScale(double gain, double gap, double horizon, double rate, double curvature) {
  if (guardSlack(gain, gap, horizon, rate, curvature) >= 0.0) return 1.0;
  const double g = horizon * rate;
  double root = 0.0;
  if (!(gap > 0.0)) {
    // s·g − s²·E ≥ −tolerance: s ≤ g/E when the pair opens, else only s = 0.
    root = (g > 0.0 && curvature > 0.0) ? g / curvature : 0.0;
  } else {
    // k·g₀ + s·g − s²·E ≥ 0, concave in s and positive at 0: s up to the positive root.
    const double kd = gain * gap;
    root = curvature > 0.0 ? (g + std::sqrt(g * g + 4.0 * curvature * kd)) / (2.0 * curvature) : -kd / g;
  }
  // Just inside the root, so that rounding cannot land on the wrong side.
  return std::clamp(root * (1.0 - 1e-9), 0.0, 1.0);
}

double anchoredAdmissibleScale(const GuardProblem& problem, const BothArmsVector& x) {
  const int n = problem.size;
  BothArmsVector trial = x;
  auto keeps = [&](double s) {
    trial.head(n) = problem.anchor.head(n) + s * (x.head(n) - problem.anchor.head(n));
    return guardSatisfied(problem, trial);
  };
  return largestKeepingScale(keeps, 30);  // to 1e-9 of the step from the anchor
}

bool guardSatisfied(const GuardProblem& problem, const BothArmsVector& qdot) {
  for (int c = 0; c < problem.count; ++c)
    if (!(constraintSlack(problem, c, qdot) >= 0.0)) return false;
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
    // Hildreth in the metric W: each dual step moves x along W⁻¹a_c, and a_cᵀW⁻¹a_c stands
    // for the row's squared norm.
    const BothArmsVector inverse_weight =
        problem.inverse_weight.size() >= n ? BothArmsVector(problem.inverse_weight.head(n)) : BothArmsVector::Ones(n);
    std::array<BothArmsVector, kMaxGuardPairs> directions;
    std::array<double, kMaxGuardPairs> direction_norm{};  // for the convergence test
    for (int c = 0; c < problem.count; ++c) {
      const auto index = static_cast<size_t>(c);
      directions[index] = problem.rows.row(c).head(n).transpose().cwiseProduct(inverse_weight);
      row_norm2[index] = problem.rows.row(c).head(n).dot(directions[index].transpose());
      direction_norm[index] = directions[index].norm();
    }
    BothArmsVector unclipped = nominal;
    for (int pass = 0; pass < kPasses; ++pass) {
      for (int c = 0; c < problem.count; ++c) {
        const GuardConstraint& constraint = problem.constraints[static_cast<size_t>(c)];
        const double curvature = kCurvatureInflation * guardCurvature(constraint, x, problem.horizon);
        bound[static_cast<size_t>(c)] =
            (constraint.gap > 0.0 ? curvature - problem.gain * constraint.gap : curvature) / problem.horizon;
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
          unclipped.head(n) += step * directions[index];
          x.head(n) = unclipped.head(n).cwiseMax(problem.lower.head(n)).cwiseMin(problem.upper.head(n));
          largest_step = std::max(largest_step, std::abs(step) * direction_norm[index]);
        }
        if (largest_step < 1e-12) break;
      }
      if (guardSatisfied(problem, x)) break;
    }
    // Exact safety net: the largest s ∈ [0, 1] that keeps every pair's promise, scaling
    // toward zero (closed form) or toward the braking command (bisection).
    double scale = 1.0;
    const bool anchored = problem.anchor.head(n).squaredNorm() > 0.0;
    if (anchored) {
      scale = anchoredAdmissibleScale(problem, x);
    } else {
      for (int c = 0; c < problem.count; ++c) {
        const GuardConstraint& constraint = problem.constraints[static_cast<size_t>(c)];
        scale = std::min(scale, guardAdmissibleScale(problem.gain, constraint.gap, problem.horizon, rowDot(problem, c, x),
                                                     guardCurvature(constraint, x, problem.horizon)));
      }
    }
    if (scale < 1.0) {
      x.head(n) = problem.anchor.head(n) + scale * (x.head(n) - problem.anchor.head(n));
      result.scale = scale;
    }
    result.acted = true;
  }
  command.head(n) = x.head(n);
  if (!command.head(n).allFinite()) {
    command.head(n) = problem.anchor.head(n);
    result.acted = true;
    result.scale = 0.0;
  }
  return result;
}

}  // namespace sg::runtime
