#pragma once
/// @file
/// The guard of DESIGN.md 2.6a: the smallest change of the joint command q̇ = [q̇_L; q̇_R]
/// (least squares in joint space) that keeps a promise for the guarded pairs.
///
/// Execution assumption. The command is held from one tick to the next, dt = 1/rate_hz, and
/// may be late by up to RuntimeOptions::late_ticks ticks: the guard works over the horizon
/// H = (1 + late_ticks)·dt and its promise holds for any hold time t ∈ [0, H].
///
/// Promise, for a pair with gap d = ‖p_i − p_j‖ − r_i − r_j and clearance c
/// (controller.guard_clearance), g = d − c:
///     g > 0:  d(t) − c ≥ (1 − k)·g > 0  for t ∈ [0, H]   (k = RuntimeOptions::guard_gain)
///     g ≤ 0:  d(t) ≥ d                   for t ∈ [0, H]   (a pair at or inside the clearance
///                                                          does not get closer)
/// Why it holds: the distance ‖x‖ of the centers' difference is convex, so
/// ‖x + Δx‖ ≥ ‖x‖ + n̂ᵀΔx with n̂ = x/‖x‖ (the rotation of n̂ can only help). The center
/// displacement after t differs from its first-order part t·J·q̇ by at most
/// ½·reach·(t·‖q̇_{1..frame}‖₁)², because every second derivative ∂²p/∂q_a∂q_b of the chain
/// has norm ≤ ‖p − o‖ ≤ reach (revolute) or ≤ 1 (prismatic), whatever the configuration
/// along the way. Hence d(t) ≥ f(t) = d + t·aᵀq̇ − ½t²·R with ½H²·R = E(q̇) =
/// ½H²(reach_i‖q̇_i‖₁² + reach_j‖q̇_j‖₁²) and a the row with ḋ = aᵀq̇. f is concave, so
/// f(0) = d and f(H) ≥ target bound it on all of [0, H]. The guard therefore enforces
///     g > 0:  k·g + H·aᵀq̇ − E(q̇) ≥ 0,      g ≤ 0:  H·aᵀq̇ − E(q̇) ≥ 0
/// (the second: a touching pair must open faster than curvature can close it, not only to
/// first order).
///
/// Solution. The quadratic term is frozen at the current estimate, giving the QP
///     min ‖q̇ − q̇_nom‖²_W  s.t.  aᵀq̇ ≥ (E − k·g)/H (g > 0), aᵀq̇ ≥ E/H (g ≤ 0),  lo ≤ q̇ ≤ hi,
/// solved by dual coordinate ascent (Hildreth) with the box kept in the primal
/// (q̇ = clip(q̇_nom + W⁻¹Σλ_c a_c)); it is re-solved once with E of the solution. W is
/// diagonal, the identity unless the controller weighs one arm's joints more (yielding). A final
/// exact check scales the command toward zero by the largest s ∈ [0, 1] that satisfies
/// every pair's quadratic inequality (k·g + s·H·aᵀq̇ − s²E is concave in s and positive at
/// 0; s·(H·aᵀq̇ − s·E) ≥ 0 for s ≤ H·aᵀq̇/E): q̇ = 0 always does, and 0 lies in the box, so
/// the promise never depends on the iteration having converged.
///
/// Acceleration limits. The arm cannot stop at once, so H is the braking horizon
/// H_b = (1 + late_ticks)·dt + T/2, T a bound of the stop time of any command in the box when
/// every joint decelerates in proportion (the displacement is then τ·q̇ with τ up to H_b:
/// the same ray, so the same bound, and f concave makes a larger H_b only more cautious).
/// Zero is then not always in the box: the safety net scales toward `anchor`, the braking
/// command, instead. The braking command stays on the ray the previous tick certified, so
/// when nothing else keeps the promise the arms brake along a path already known to be clear.
///
/// Which pairs are guarded, and the pairs that are not, is the controller's business (see
/// pair_scan.h): it checks the promise on every evaluated pair, guards the ones the
/// command would break or that come into the guard zone, and scales the final command for
/// any that the guarded set could not hold. It also hands the guard a nominal command that
/// already carries a faded copy of the last tick's correction (RuntimeOptions::guard_memory),
/// and while an arm yields it weighs the passing arm's joints more (inverse_weight).
#include <array>

#include "sphereguard/runtime/runtime_types.h"

namespace sg::runtime {

/// One guarded pair's promise: its gap and which joint velocities move its two spheres.
struct GuardConstraint {
  double gap = 0;                 ///< g = d − c, the gap above the clearance
  int offset_a = 0;               ///< q̇ entries moving sphere i: [offset_a, offset_a + columns_a)
  int columns_a = 0;              ///< (see offset_a)
  int offset_b = 0;               ///< the same for sphere j
  int columns_b = 0;              ///< (0 for a body sphere)
  /// reach_i, reach_j: the bound on the second derivatives of each sphere center (the
  /// curvature term E above).
  double reach_a = 0;
  double reach_b = 0;             ///< (see reach_a)
};

/// The guard's problem of one tick: the constraints, their rows and the joint command box.
struct GuardProblem {
  int size = 0;                   ///< n_left + n_right
  int count = 0;                  ///< constraints in use (≤ kMaxGuardPairs)
  double horizon = 0.04;          ///< H
  double gain = 0.5;              ///< k
  std::array<GuardConstraint, kMaxGuardPairs> constraints{};  ///< the first `count` in use
  /// Row c: ḋ_c = rows.row(c) · q̇.
  Eigen::Matrix<double, kMaxGuardPairs, Eigen::Dynamic, Eigen::RowMajor, kMaxGuardPairs, 2 * kMaxDof> rows;
  /// Every vector below has `size` entries.
  BothArmsVector lower, upper;    ///< joint command box (contains `anchor`)
  /// W⁻¹: per joint, how much of the correction it takes (larger: cheaper to change). Empty
  /// means the identity.
  BothArmsVector inverse_weight;
  /// The command the safety net falls back to: zero, or with acceleration limits the braking
  /// command (every joint decelerating to reach zero together), which the previous tick's
  /// promise covers.
  BothArmsVector anchor;
};

/// What applyGuard did to the command.
struct GuardResult {
  bool acted = false;             ///< the command was changed
  double scale = 1.0;             ///< final scaling toward stopping (1 = none needed)
  int sweeps = 0;                 ///< coordinate-ascent sweeps used
};

/// Curvature term E(q̇) of constraint `c` over the horizon (see above).
double guardCurvature(const GuardConstraint& c, const BothArmsVector& qdot, double horizon);

/// The promise's left side: k·g + H·aᵀq̇ − E(q̇) (g > 0) or H·aᵀq̇ − E(q̇) (g ≤ 0); ≥ 0 keeps it.
double guardSlack(double gain, double gap, double horizon, double rate, double curvature);

/// Largest s ∈ [0, 1] with guardSlack(gain, gap, H, s·rate, s²·curvature) ≥ 0 (rate = aᵀq̇).
double guardAdmissibleScale(double gain, double gap, double horizon, double rate, double curvature);

/// Largest s ∈ [0, 1] with keeps(s), for a predicate whose true set is an interval starting at
/// 0 (1 when keeps(1); 0 when not even keeps(0)), by `steps` bisections.
template <class Keeps>
double largestKeepingScale(Keeps&& keeps, int steps) {
  if (keeps(1.0)) return 1.0;
  if (!keeps(0.0)) return 0.0;
  double good = 0.0, bad = 1.0;
  for (int step = 0; step < steps; ++step) {
    const double middle = 0.5 * (good + bad);
    (keeps(middle) ? good : bad) = middle;
  }
  return good;
}

/// Largest s ∈ [0, 1] for which q̇(s) = anchor + s·(x − anchor) keeps every constraint's
/// promise. The slack of each is concave in s (linear rate, convex curvature), so the set of
/// good s is an interval; it starts at 0 when the anchor keeps the promise, and the bisection
/// returns 0 when it does not.
double anchoredAdmissibleScale(const GuardProblem& problem, const BothArmsVector& x);

/// True when q̇ keeps every constraint's promise.
bool guardSatisfied(const GuardProblem& problem, const BothArmsVector& qdot);

/// `command` holds the nominal command on entry (inside the box) and the guarded one on
/// return. Allocation-free.
GuardResult applyGuard(const GuardProblem& problem, BothArmsVector& command);

}  // namespace sg::runtime
