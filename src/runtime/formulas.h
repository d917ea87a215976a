#pragma once
// The formulas of DESIGN.md 2.3-2.6, one function each, so that tests can check every one
// against hand-computed values and the controller uses exactly the same code.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "runtime/runtime_types.h"

namespace sg::runtime {

// β_ij = (‖p_i − p_j‖ − r_i − r_j) / (m_i + m_j)   (DESIGN 2.3)
double sensitivityIndex(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j, double r_i, double r_j, double m_i,
                        double m_j);

// v = V_max / (1 + exp((2β − 1)α)) for β < 1, 0 otherwise   (DESIGN 2.4). The same sigmoid
// below β = 0 (no jump to V_max there: at β = 0 it gives V_max/(1 + e^{−α})).
double repulsiveSpeed(double beta_min, double v_max, double alpha);

// Unit vector from p_j to p_i; `fallback` (unit) when the centers coincide, so the
// direction is always defined.
Eigen::Vector3d repulsionDirection(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j,
                                   const Eigen::Vector3d& fallback);

// γ: angle between the linear part of the repulsion-induced end-effector velocity and the
// planned linear velocity; 0 when either is zero (no repulsion: nothing to compare).
double projectionAngle(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear);

// s = 1 + ‖ẋ_rep,lin‖ cos γ / ‖v_o‖ = 1 + ẋ_rep,lin·v_o / ‖v_o‖²   (DESIGN 2.6); needs v_o ≠ 0.
// Unbounded as ‖v_o‖ → 0: the controller uses boundedProjectionScale.
double projectionScale(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear);

// projectionScale clamped to [−limit, limit] (1 when v_o = 0, where it is not used).
double boundedProjectionScale(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear,
                              double limit);

// Weight of the path-keeping projection against the at-rest fallback: smoothstep of
// ‖v_o‖/blend_speed, 0 at rest, 1 from blend_speed up, C¹ in between.
double projectionBlend(double planned_speed, double blend_speed);

// The twist the projection asks the end effector for, before the blend: s·v_o for the
// linear part, clamp(s, −1, 1)·ω_o for the angular part (never faster than planned).
Twist projectedTwist(const Twist& plan, double s);

// J⁺y = Jᵀ(JJᵀ + λ²I)⁻¹y, the damped least-squares pseudo-inverse, for a Rows × n Jacobian
// (Rows = 3 or 6), in two steps so that one factorization serves several right-hand sides.
// The Rows × Rows solve is fixed-size and `llt` the caller's preallocated factorization: no
// heap allocation.
template <int Rows>
using RowsJacobian = Eigen::Matrix<double, Rows, Eigen::Dynamic, Eigen::ColMajor, Rows, kMaxDof>;

template <int Rows>
void factorDampedGram(const RowsJacobian<Rows>& jacobian, double lambda, Eigen::LLT<Eigen::Matrix<double, Rows, Rows>>& llt) {
  Eigen::Matrix<double, Rows, Rows> gram = jacobian.lazyProduct(jacobian.transpose());
  gram.diagonal().array() += lambda * lambda;
  llt.compute(gram);
}

template <int Rows>
void applyDampedPseudoInverse(const RowsJacobian<Rows>& jacobian, const Eigen::LLT<Eigen::Matrix<double, Rows, Rows>>& llt,
                              const Eigen::Matrix<double, Rows, 1>& y, JointVector& x) {
  const Eigen::Matrix<double, Rows, 1> w = llt.solve(y);
  x.resize(jacobian.cols());
  x.noalias() = jacobian.transpose().lazyProduct(w);
}

template <int Rows>
void dampedLeastSquares(const RowsJacobian<Rows>& jacobian, const Eigen::Matrix<double, Rows, 1>& y, double lambda,
                        Eigen::LLT<Eigen::Matrix<double, Rows, Rows>>& llt, JointVector& x) {
  factorDampedGram<Rows>(jacobian, lambda, llt);
  applyDampedPseudoInverse<Rows>(jacobian, llt, y, x);
}

}  // namespace sg::runtime
