#pragma once
// The guard of DESIGN.md 2.6a: the smallest change of the joint command q̇ = [q̇_L; q̇_R]
// (least squares in joint space) such that no guarded pair's gap can close within a tick.
//
// Promise. For a guarded pair with gap d > 0, after integrating q ← q + q̇·dt,
//     d_next ≥ (1 − k)·d > 0.
// Why it holds: the distance ‖x‖ of the centers' difference is convex, so
// ‖x + Δx‖ ≥ ‖x‖ + n̂ᵀΔx with n̂ = x/‖x‖ (the rotation of n̂ during the tick can only help).
// The center displacement differs from its first-order part J·q̇·dt by at most
// ½·reach·(dt·‖q̇_{1..frame}‖₁)², because every second derivative ∂²p/∂q_a∂q_b of a
// revolute chain is ω_a × (ω_b × (p − o_b)), of norm ≤ ‖p − o_b‖ ≤ reach. Hence
//     d_next ≥ d + dt·aᵀq̇ − E(q̇),  E(q̇) = ½dt²(reach_i‖q̇_i‖₁² + reach_j‖q̇_j‖₁²),
// and the guard enforces  k·d + dt·aᵀq̇ − E(q̇) ≥ 0  (a = the row with ḋ = aᵀq̇).
//
// Solution. The quadratic term is frozen at the current estimate, giving the QP
//     min ‖q̇ − q̇_nom‖²  s.t.  aᵀq̇ ≥ (E − k·d)/dt (each pair),  lo ≤ q̇ ≤ hi,
// solved by dual coordinate ascent (Hildreth) with the box kept in the primal
// (q̇ = clip(q̇_nom + Σλ_c a_c)); it is re-solved once with E of the solution. A final
// exact check scales the command toward zero by the largest c ∈ [0, 1] that satisfies
// every pair's quadratic inequality: q̇ = 0 always does (k·d > 0), and 0 lies in the box,
// so the promise never depends on the iteration having converged. Pairs already in
// contact (d ≤ 0) get ḋ ≥ 0 (do not make it worse).
#include <array>

#include "runtime/runtime_types.h"

namespace sg::runtime {

struct GuardConstraint {
  double gap = 0;                 // d = ‖p_i − p_j‖ − r_i − r_j
  int offset_a = 0, columns_a = 0;  // q̇ entries moving sphere i: [offset_a, offset_a + columns_a)
  int offset_b = 0, columns_b = 0;  // the same for sphere j (columns_b = 0 for a body sphere)
  double reach_a = 0, reach_b = 0;
};

struct GuardProblem {
  int size = 0;                   // n_left + n_right
  int count = 0;                  // constraints in use (≤ kMaxGuardPairs)
  double dt = 0.02;
  double gain = 0.5;              // k
  std::array<GuardConstraint, kMaxGuardPairs> constraints{};
  // Row c: ḋ_c = rows.row(c) · q̇.
  Eigen::Matrix<double, kMaxGuardPairs, Eigen::Dynamic, Eigen::RowMajor, kMaxGuardPairs, 2 * kMaxDof> rows;
  BothArmsVector lower, upper;    // joint velocity box (contains 0)
};

struct GuardResult {
  bool acted = false;             // the command was changed
  double scale = 1.0;             // final scaling toward stopping (1 = none needed)
  int sweeps = 0;                 // coordinate-ascent sweeps used
};

// Second-order margin E(q̇) of constraint `c` (see above).
double guardMargin(const GuardConstraint& c, const BothArmsVector& qdot, double dt);

// True when q̇ keeps every constraint's promise: k·d + dt·aᵀq̇ − E(q̇) ≥ 0 (d > 0), aᵀq̇ ≥ 0 (d ≤ 0).
bool guardSatisfied(const GuardProblem& problem, const BothArmsVector& qdot);

// `command` holds the nominal command on entry (inside the box) and the guarded one on
// return. Allocation-free.
GuardResult applyGuard(const GuardProblem& problem, BothArmsVector& command);

}  // namespace sg::runtime
