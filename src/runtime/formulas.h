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

// v = V_max / (1 + exp((2β − 1)α)) for β < 1, 0 otherwise   (DESIGN 2.4)
double repulsiveSpeed(double beta_min, double v_max, double alpha);

// Unit vector from p_j to p_i; `fallback` (unit) when the centers coincide, so the
// direction is always defined.
Eigen::Vector3d repulsionDirection(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j,
                                   const Eigen::Vector3d& fallback);

// γ: angle between the linear part of the repulsion-induced end-effector velocity and the
// planned linear velocity; 0 when either is zero (no repulsion: nothing to compare).
double projectionAngle(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear);

// s = 1 + ‖ẋ_rep,lin‖ cos γ / ‖v_o‖ = 1 + ẋ_rep,lin·v_o / ‖v_o‖²   (DESIGN 2.6); needs v_o ≠ 0.
double projectionScale(const Eigen::Vector3d& repulsion_linear, const Eigen::Vector3d& planned_linear);

// x = Jᵀ (J Jᵀ + λ² I)⁻¹ y: the damped least-squares pseudo-inverse applied to y, for a
// Rows × n Jacobian (Rows = 3 or 6). The Rows × Rows solve is fixed-size, `llt` is the
// caller's preallocated factorization: no heap allocation.
template <int Rows>
void dampedLeastSquares(const Eigen::Matrix<double, Rows, Eigen::Dynamic, Eigen::ColMajor, Rows, kMaxDof>& jacobian,
                        const Eigen::Matrix<double, Rows, 1>& y, double lambda,
                        Eigen::LLT<Eigen::Matrix<double, Rows, Rows>>& llt, JointVector& x) {
  Eigen::Matrix<double, Rows, Rows> gram = jacobian.lazyProduct(jacobian.transpose());
  gram.diagonal().array() += lambda * lambda;
  llt.compute(gram);
  const Eigen::Matrix<double, Rows, 1> w = llt.solve(y);
  x.resize(jacobian.cols());
  x.noalias() = jacobian.transpose().lazyProduct(w);
}

}  // namespace sg::runtime
