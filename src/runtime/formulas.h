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
/// The factor is fixed-size (Eigen's LLT took a fifth of a tick on its 6 × 6 solves) and
/// lives in the caller's workspace: no heap allocation.
template <int Rows>
using RowsJacobian = Eigen::Matrix<double, Rows, Eigen::Dynamic, Eigen::ColMajor, Rows, kMaxDof>;

/// The inverse of a symmetric 3 × 3 matrix by its cofactors, when it is well conditioned:
/// det > 1e-4·trace³, which bounds its condition number below 1e4 (det/trace³ ≤ λ_min/λ_max).
/// False otherwise, and `inverse` is then left unspecified. Cofactors lose accuracy as the
/// condition number grows; below that bound they keep a 6 × 6 solve to 1e-10 or better.
inline bool invertWellConditioned3(const Eigen::Matrix3d& g, Eigen::Matrix3d& inverse) {
  const double c00 = g(1, 1) * g(2, 2) - g(1, 2) * g(1, 2);
  const double c01 = g(0, 2) * g(1, 2) - g(0, 1) * g(2, 2);
  const double c02 = g(0, 1) * g(1, 2) - g(0, 2) * g(1, 1);
  const double det = g(0, 0) * c00 + g(0, 1) * c01 + g(0, 2) * c02;
  const double trace = g(0, 0) + g(1, 1) + g(2, 2);
  if (!(det > 1e-4 * trace * trace * trace) || !(g(0, 0) > 0.0) || !(g(1, 1) > 0.0) || !(g(2, 2) > 0.0)) return false;
  const double r = 1.0 / det;
  inverse(0, 0) = c00 * r;
  inverse(0, 1) = inverse(1, 0) = c01 * r;
  inverse(0, 2) = inverse(2, 0) = c02 * r;
  inverse(1, 1) = (g(0, 0) * g(2, 2) - g(0, 2) * g(0, 2)) * r;
  inverse(1, 2) = inverse(2, 1) = (g(0, 1) * g(0, 2) - g(0, 0) * g(1, 2)) * r;
  inverse(2, 2) = (g(0, 0) * g(1, 1) - g(0, 1) * g(0, 1)) * r;
  return true;
}

/// G⁻¹ of a symmetric positive semi-definite G (Rows = 3 or 6).
///
/// The inverse is formed once per factorization, so that each solve is one small product
/// instead of two triangular substitutions. When G is well conditioned (the usual case with
/// damping), it comes in closed form: by cofactors for 3 × 3, and for 6 × 6 by the Schur
/// complement of its 3 × 3 blocks. These take two divisions where a factorization takes six
/// in one chain of dependent steps, which made the factorization the slowest part of a
/// tick's solves. Otherwise (near a singularity, or λ = 0 on a singular J) a factorization
/// G = L·D·Lᵀ, whose pivots that are not positive give their direction a zero inverse
/// instead of a NaN, so the solve stays finite and leaves that direction out.
template <int Rows>
struct GramFactor {
  static_assert(Rows == 3 || Rows == 6, "a Gram matrix of 3 or 6 rows");
  Eigen::Matrix<double, Rows, Rows> inverse = Eigen::Matrix<double, Rows, Rows>::Zero();  ///< G⁻¹ (pivots as above)

  /// Forms G⁻¹ (G symmetric).
  void compute(const Eigen::Matrix<double, Rows, Rows>& gram) {
    if constexpr (Rows == 3) {
      if (invertWellConditioned3(gram, inverse)) return;
    } else {
      // G = [A B; Bᵀ C]: with X = A⁻¹B and S = C − BᵀX (the Schur complement),
      // G⁻¹ = [A⁻¹ + X S⁻¹ Xᵀ, −X S⁻¹; −S⁻¹ Xᵀ, S⁻¹].
      Eigen::Matrix3d a_inverse, s_inverse;
      if (invertWellConditioned3(gram.template topLeftCorner<3, 3>(), a_inverse)) {
        const Eigen::Matrix3d x = a_inverse * gram.template topRightCorner<3, 3>();
        const Eigen::Matrix3d schur =
            gram.template bottomRightCorner<3, 3>() - gram.template topRightCorner<3, 3>().transpose() * x;
        if (invertWellConditioned3(schur, s_inverse)) {
          const Eigen::Matrix3d x_s = x * s_inverse;
          inverse.template topLeftCorner<3, 3>() = a_inverse + x_s * x.transpose();
          inverse.template topRightCorner<3, 3>() = -x_s;
          inverse.template bottomLeftCorner<3, 3>() = -x_s.transpose();
          inverse.template bottomRightCorner<3, 3>() = s_inverse;
          return;
        }
      }
    }
    factoredInverse(gram);
  }

  /// G⁻¹y.
  Eigen::Matrix<double, Rows, 1> solve(const Eigen::Matrix<double, Rows, 1>& y) const { return inverse * y; }

 private:
  // G = L·D·Lᵀ (L unit lower triangular, D diagonal), then G⁻¹ = L⁻ᵀD⁻¹L⁻¹: as accurate as
  // Cholesky, without its square roots.
  void factoredInverse(const Eigen::Matrix<double, Rows, Rows>& gram) {
    double lower[Rows][Rows] = {};   // L below the diagonal (row, column)
    double scaled[Rows][Rows] = {};  // L(i, k)·d_k
    double inverse_pivot[Rows] = {};
    for (int j = 0; j < Rows; ++j) {
      for (int i = j; i < Rows; ++i) {
        double value = gram(i, j);
        for (int k = 0; k < j; ++k) value -= scaled[i][k] * lower[j][k];
        scaled[i][j] = value;
      }
      const double pivot = scaled[j][j];
      inverse_pivot[j] = pivot > 0.0 ? 1.0 / pivot : 0.0;
      for (int i = j + 1; i < Rows; ++i) lower[i][j] = scaled[i][j] * inverse_pivot[j];
      if (!(pivot > 0.0))
        for (int i = j + 1; i < Rows; ++i) scaled[i][j] = 0.0;
    }
    // M = L⁻¹ (unit lower triangular), then G⁻¹ = Mᵀ·D⁻¹·M.
    double m[Rows][Rows] = {};
    for (int c = 0; c < Rows; ++c) {
      m[c][c] = 1.0;
      for (int i = c + 1; i < Rows; ++i) {
        double value = 0.0;
        for (int k = c; k < i; ++k) value -= lower[i][k] * m[k][c];
        m[i][c] = value;
      }
    }
    for (int r = 0; r < Rows; ++r)
      for (int c = 0; c <= r; ++c) {
        double value = 0.0;
        for (int k = r; k < Rows; ++k) value += m[k][r] * inverse_pivot[k] * m[k][c];
        inverse(r, c) = value;
        inverse(c, r) = value;
      }
  }
};

/// Factors JJᵀ + λ²I into `factor`: the first step of J⁺y. The Gram matrix is summed one
/// column of J at a time (fixed-size outer products, which vectorize; a product over the
/// dynamic inner dimension did not).
template <int Rows>
void factorDampedGram(const RowsJacobian<Rows>& jacobian, double lambda, GramFactor<Rows>& factor) {
  Eigen::Matrix<double, Rows, Rows> gram = Eigen::Matrix<double, Rows, Rows>::Identity() * (lambda * lambda);
  for (Eigen::Index k = 0; k < jacobian.cols(); ++k) {
    const Eigen::Matrix<double, Rows, 1> column = jacobian.col(k);
    gram.noalias() += column * column.transpose();
  }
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
