#pragma once
// The two passes of a tick over the evaluated sphere pairs, each with a broad phase on the
// model's sphere groups (one bounding capsule per arm frame or body link):
//
//  1. findClosestPair: β_min and its pair (DESIGN 2.3). A block of pairs is skipped when its
//     groups' bounding spheres prove that no pair of it can change the result: every β ≥ 1
//     (no repulsion there), or above the kNearPairs smallest found so far (and above the
//     left/right and elbow minima, for blocks that compete for them).
//  2. scanGuardPairs: the guard's promise (guard.h) checked on every pair under a command,
//     guarded or not. A block is skipped when its groups' speed bounds prove that every pair
//     keeps the promise and stays out of the guard zone. `Select` collects the pairs to
//     guard, most urgent first; `Verify` finds the pairs the guarded command still breaks.
#include <algorithm>
#include <array>
#include <limits>

#include "sphereguard/runtime/controller_model.h"
#include "sphereguard/runtime/workspace.h"

namespace sg::runtime {

// World centers and capsule axes of every sphere group (after the arms' forward kinematics).
void updateGroupCenters(const ControllerModel& model, Workspace& workspace);

// World center of each end of a pair.
Eigen::Vector3d pairCenterA(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair);
Eigen::Vector3d pairCenterB(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair);

struct ClosestPair {
  // Exact when below 1; at or above 1 a lower bound (the broad phase skipped those pairs),
  // +inf when the model has no pairs.
  double beta = std::numeric_limits<double>::infinity();
  SpherePair pair;
  double cross_beta = std::numeric_limits<double>::infinity();  // the same over left/right pairs
  SpherePair cross_pair;
  // Per arm, the closest left/right pair whose sphere on that arm the arm's null space can
  // move (frames 1 .. dof − 1: a sphere on the last link moves with the end effector). A
  // one-arm model takes its arm/body pairs instead.
  std::array<double, kArmCount> elbow_beta{std::numeric_limits<double>::infinity(),
                                           std::numeric_limits<double>::infinity()};
  std::array<SpherePair, kArmCount> elbow_pair{};
  // The kNearPairs pairs of smallest β below 1, smallest first (near[0] is `pair` when
  // beta < 1): guarded mode blends the repulsion over those near the minimum, so that the
  // command does not jump when the closest pair changes.
  static constexpr int kNearPairs = 3;
  std::array<SpherePair, kNearPairs> near{};
  std::array<double, kNearPairs> near_beta{};
  int near_count = 0;
};

ClosestPair findClosestPair(const ControllerModel& model, Workspace& workspace);

// Lower bound of the gap between any sphere of group a and any of group b from their
// capsules (tighter than the bounding spheres of updateBlockGaps for elongated groups).
double groupCapsuleGapBound(const ControllerModel& model, const Workspace& workspace, int group_a, int group_b);

// This tick's gap bound of every block from its groups' bounding spheres (after
// updateGroupCenters), and the block whose bound of β is smallest (findClosestPair starts
// there); the capsule bounds are left to blockGap. The positions do not change
// within a tick, so every scan of the tick shares them.
void updateBlockGaps(const ControllerModel& model, Workspace& workspace);

// The capsules' bound of block `index` (computed at most once a tick), or `sphere_gap` when
// that is larger.
double blockCapsuleGap(const ControllerModel& model, Workspace& workspace, int index, double sphere_gap);

// Lower bound of the gap between the spheres of block `index`: the bounding spheres' when it
// is already above `enough` (strictly), else the larger of it and the capsules'. Inline: the
// scans ask it of every block, and most answer with the first comparison.
inline double blockGap(const ControllerModel& model, Workspace& workspace, int index, double enough) {
  const double sphere_gap = workspace.block_gaps[index];
  if (sphere_gap > enough) return sphere_gap;
  return blockCapsuleGap(model, workspace, index, sphere_gap);
}

// The same as a bound of β over the block's pairs.
inline double blockBetaBound(const ControllerModel& model, Workspace& workspace, int index, double enough = 1.0) {
  const PairBlock& block = model.blocks()[static_cast<size_t>(index)];
  return blockGap(model, workspace, index, enough * block.inverse_min_weight) * block.min_weight;
}

inline double pairBeta(const ControllerModel& model, const Workspace& workspace, const EvaluatedPair& pair) {
  return ((pairCenterA(model, workspace, pair.pair) - pairCenterB(model, workspace, pair.pair)).norm() -
          pair.radius_sum) *
         pair.weight;
}

// Calls visit(pair, beta) for every evaluated pair with β < 1 (the all_active_pairs option).
template <class Visit>
void forEachActivePair(const ControllerModel& model, Workspace& workspace, Visit visit) {
  for (int index = 0; index < static_cast<int>(model.blocks().size()); ++index) {
    const PairBlock& block = model.blocks()[static_cast<size_t>(index)];
    if (!(blockBetaBound(model, workspace, index) < 1.0)) continue;
    for (int p = block.begin; p < block.end; ++p) {
      const EvaluatedPair& pair = model.pairs()[static_cast<size_t>(p)];
      const double beta = pairBeta(model, workspace, pair);
      if (beta < 1.0) visit(pair.pair, beta);
    }
  }
}

// The velocity field of every frame of `arm` under the joint command q̇ (see ArmMotion).
void computeArmMotion(const ModelArm& arm, const kin::ChainPose& pose, const JointVector& qdot, ArmMotion& motion);

// One pair under a command (its velocity field in workspace.arms[·].motion).
struct PairOutlook {
  Eigen::Vector3d normal;   // n̂, from b's center to a's
  double gap = 0;           // g = d − clearance
  double rate = 0;          // ḋ = n̂ᵀ(v_a − v_b)
  double curvature = 0;     // E over the horizon
  // Lower bound of g after the horizon: g + H·ḋ − E.
  double worstGap(double horizon) const { return gap + horizon * rate - curvature; }
};

// Select and Verify as below; Check only answers whether the command breaks any promise (it
// stops at the first, and adds nothing).
enum class ScanPurpose { Select, Verify, Check };

struct ScanResult {
  int violations = 0;       // pairs whose promise the command breaks
  int added = 0;            // Verify: of those, the ones appended to the guarded set
  double scale = 1.0;       // Verify: largest s ∈ [0, 1] such that s·q̇ keeps every pair's promise
  int pairs_checked = 0;    // pairs evaluated one by one (the rest were skipped by the broad phase)
};

// Checks every pair under the command whose motion is in workspace.arms[·].motion.
// Select: fills workspace.guard_pairs with the pairs the command breaks or whose worst-case
// index after the horizon, (g + H·ḋ − E)/(m_a + m_b), is below β_guard; the kMaxGuardPairs
// with the smallest worst-case gap. Verify: appends the pairs the command breaks that are not
// guarded yet (while there is room) and computes the scale that keeps them all.
ScanResult scanGuardPairs(const ControllerModel& model, Workspace& workspace, ScanPurpose purpose);

}  // namespace sg::runtime
