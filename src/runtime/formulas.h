#pragma once
/// @file
/// The formulas of DESIGN.md 2.3-2.6, one function each, so that tests can check every one
/// against hand-computed values and the controller uses exactly the same code.
#include <Eigen/Core>
#include <cmath>

#include "sphereguard/runtime/runtime_types.h"

namespace sg::runtime {

/// β_ij = (‖p_i − p_j‖ − r_i − r_j) / (m_i + m_j)   (DESIGN 2.3)
double sensitivityIndex(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j, double r_i, double r_j, double m_i,
                        double m_j);

/// v = V_max / (1 + exp((2β − 1)α)) for β < 1, 0 otherwise   (DESIGN 2.4). The same sigmoid
/// below β = 0 (no jump to V_max there: at β = 0 it gives V_max/(1 + e^{−α})).
double repulsiveSpeed(double beta_min, double v_max, double alpha);

/// Unit vector from p_j to p_i; `fallback` (unit) when the centers coincide, so the
/// direction is always defined.
Eigen::Vector3d repulsionDirection(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j,
                                   const Eigen::Vector3d& fallback);

/// γ: angle between the linear part of the repulsion-induced end-effector velocity and the
/// planned linear velocity; 0 when either is zero (no repulsion: nothing to compare).
double projectionAngle(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear);

/// s = 1 + ‖ẋ_rep,lin‖ cos γ / ‖v_o‖ = 1 + ẋ_rep,lin·v_o / ‖v_o‖²   (DESIGN 2.6); needs v_o ≠ 0.
/// Unbounded as ‖v_o‖ → 0: the controller uses boundedProjectionScale.
double projectionScale(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear);

/// projectionScale clamped to [−limit, limit] (1 when v_o = 0, where it is not used).
double boundedProjectionScale(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear,
                              double limit);

/// Weight of the path-keeping projection against the at-rest fallback: smoothstep of
/// ‖v_o‖/blend_speed, 0 at rest, 1 from blend_speed up, C¹ in between.
double projectionBlend(double planned_speed, double blend_speed);

/// The twist the projection asks the end effector for, before the blend: s·v_o for the
/// linear part, clamp(s, −1, 1)·ω_o for the angular part (never faster than planned).
Twist projectedTwist(const Twist& plan, double s);

/// J⁺y = Jᵀ(JJᵀ + λ²I)⁻¹y, the damped least-squares pseudo-inverse, for a Rows × n Jacobian
/// (Rows = 3 or 6), in two steps so that one factorization serves several right-hand sides.
/// The Rows × Rows Cholesky factor is fixed-size, written out with plain loops (Eigen's LLT
/// took a fifth of a tick on its 6 × 6 solves), and lives in the caller's workspace: no heap
/// allocation.
template <int Rows>
using RowsJacobian = Eigen::Matrix<double, Rows, Eigen::Dynamic, Eigen::ColMajor, Rows, kMaxDof>;

/// L·Lᵀ = G for a symmetric G (lower triangle read). A pivot that is not positive (λ = 0 and
/// a singular J) gives that direction a zero inverse instead of a NaN, so the solve stays
/// finite and leaves that direction out.
template <int Rows>
struct GramFactor {
  double lower[Rows][Rows] = {};        ///< L, lower triangle (row, column)
  double inverse_diagonal[Rows] = {};   ///< 1 / L(j, j), 0 for a pivot that is not positive

  /// Factors G (its lower triangle is read).
  void compute(const Eigen::Matrix<double, Rows, Rows>& gram) {
    for (int j = 0; j < Rows; ++j) {
      double pivot = gram(j, j);
      for (int k = 0; k < j; ++k) pivot -= lower[j][k] * lower[j][k];
      const double root = pivot > 0.0 ? std::sqrt(pivot) : 0.0;
      lower[j][j] = root;
      inverse_diagonal[j] = root > 0.0 ? 1.0 / root : 0.0;
      for (int i = j + 1; i < Rows; ++i) {
        double value = gram(i, j);
        for (int k = 0; k < j; ++k) value -= lower[i][k] * lower[j][k];
        lower[i][j] = value * inverse_diagonal[j];
      }
    }
  }

  /// G⁻¹y: L z = y forward, then Lᵀ w = z backward.
  Eigen::Matrix<double, Rows, 1> solve(const Eigen::Matrix<double, Rows, 1>& y) const {
    Eigen::Matrix<double, Rows, 1> w;
    for (int i = 0; i < Rows; ++i) {
      double value = y[i];
      for (int k = 0; k < i; ++k) value -= lower[i][k] * w[k];
      w[i] = value * inverse_diagonal[i];
    }
    for (int i = Rows - 1; i >= 0; --i) {
      double value = w[i];
      for (int k = i + 1; k < Rows; ++k) value -= lower[k][i] * w[k];
      w[i] = value * inverse_diagonal[i];
    }
    return w;
  }
};

/// Factors JJᵀ + λ²I into `factor`: the first step of J⁺y.
template <int Rows>
void factorDampedGram(const RowsJacobian<Rows>& jacobian, double lambda, GramFactor<Rows>& factor) {
  Eigen::Matrix<double, Rows, Rows> gram = jacobian.lazyProduct(jacobian.transpose());
  gram.diagonal().array() += lambda * lambda;
  factor.compute(gram);
}

/// x = Jᵀ(JJᵀ + λ²I)⁻¹y with the factor of factorDampedGram: the second step, one per y.
template <int Rows>
void applyDampedPseudoInverse(const RowsJacobian<Rows>& jacobian, const GramFactor<Rows>& factor,
                              const Eigen::Matrix<double, Rows, 1>& y, JointVector& x) {
  const Eigen::Matrix<double, Rows, 1> w = factor.solve(y);
  x.resize(jacobian.cols());
  x.noalias() = jacobian.transpose().lazyProduct(w);
}

/// x = J⁺y = Jᵀ(JJᵀ + λ²I)⁻¹y in one call (`factor` is the caller's scratch).
template <int Rows>
void dampedLeastSquares(const RowsJacobian<Rows>& jacobian, const Eigen::Matrix<double, Rows, 1>& y, double lambda,
                        GramFactor<Rows>& factor, JointVector& x) {
  factorDampedGram<Rows>(jacobian, lambda, factor);
  applyDampedPseudoInverse<Rows>(jacobian, factor, y, x);
}

}  // namespace sg::runtime
