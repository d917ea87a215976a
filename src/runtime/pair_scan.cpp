#include "sphereguard/runtime/pair_scan.h"

#include <algorithm>
#include <cmath>

#include "sphereguard/runtime/formulas.h"
#include "sphereguard/runtime/segment_distance.h"

namespace sg::runtime {
namespace {

const SphereGroup& groupOf(const ControllerModel& model, int index) { return model.groups()[static_cast<size_t>(index)]; }

// The broad phase's second level pays when a block has many pairs for its spheres: one test
// per sphere against the other group's bounding sphere, then only the pairs of spheres left.
bool sphereLevelPays(const SphereGroup& a, const SphereGroup& b) {
  return a.member_count + b.member_count < a.member_count * b.member_count;
}

size_t safeSlot(int arm) { return arm == kBodyArm ? static_cast<size_t>(kArmCount) : static_cast<size_t>(arm); }

Eigen::Vector3d memberCenter(const ControllerModel& model, const Workspace& workspace, const SphereGroup& group, int sphere) {
  if (group.arm == kBodyArm) return model.body()[static_cast<size_t>(sphere)].center;
  return workspace.arms[static_cast<size_t>(group.arm)].centers.col(sphere);
}

double memberRadius(const ControllerModel& model, const SphereGroup& group, int sphere) {
  if (group.arm == kBodyArm) return model.body()[static_cast<size_t>(sphere)].radius;
  return model.arm(group.arm).spheres[static_cast<size_t>(sphere)].radius;
}

// Marks the spheres of `group` for which `is_safe(sphere, gap bound to the other group's capsule)` holds.
template <class IsSafe>
void markSafeSpheres(const ControllerModel& model, Workspace& workspace, const SphereGroup& group, int other_index,
                     IsSafe is_safe) {
  const SphereGroup& other = groupOf(model, other_index);
  const Eigen::Vector3d other_start = workspace.group_starts.col(other_index);
  const Eigen::Vector3d other_end = workspace.group_ends.col(other_index);
  auto& safe = workspace.sphere_safe[safeSlot(group.arm)];
  for (int m = 0; m < group.member_count; ++m) {
    const int sphere = model.groupMembers()[static_cast<size_t>(group.first_member + m)];
    const double gap =
        std::sqrt(pointSegmentDistance2(memberCenter(model, workspace, group, sphere), other_start, other_end)) -
        memberRadius(model, group, sphere) - other.capsule_radius;
    safe[sphere] = is_safe(sphere, gap);
  }
}

bool pairMarkedSafe(const Workspace& workspace, const SpherePair& pair) {
  return workspace.sphere_safe[safeSlot(pair.arm_a)][pair.sphere_a] ||
         workspace.sphere_safe[safeSlot(pair.arm_b)][pair.sphere_b];
}

// Bounds of how far any sphere of each group can close a gap over the horizon under the
// command in workspace.arms[·].motion: H·U + E, with U the group's speed bound and E its
// curvature term. A sphere of the group at p moves at V + Ω × p, and ‖p − C‖ ≤ spread, so
// its speed is at most ‖V + Ω × C‖ + ‖Ω‖·spread.
void updateGroupMotionBounds(const ControllerModel& model, Workspace& workspace) {
  const double horizon = workspace.guard.horizon;  // the tick's (braking) horizon
  for (size_t g = 0; g < model.groups().size(); ++g) {
    const SphereGroup& group = model.groups()[g];
    const auto index = static_cast<Eigen::Index>(g);
    if (group.arm == kBodyArm) {
      workspace.group_closing[index] = 0.0;
      continue;
    }
    const ArmMotion& motion = workspace.arms[static_cast<size_t>(group.arm)].motion;
    const auto frame = static_cast<size_t>(group.frame);
    const Eigen::Vector3d center = workspace.group_centers.col(index);
    const double speed = motion.pointVelocity(group.frame, center).norm() + motion.angular[frame].norm() * group.spread;
    const double travel = motion.travel[frame];
    workspace.group_closing[index] = horizon * speed + 0.5 * horizon * horizon * group.reach * travel * travel;
  }
}

bool isGuarded(const Workspace& workspace, const SpherePair& pair) {
  for (int c = 0; c < workspace.guard_pair_count; ++c)
    if (workspace.guard_pairs[static_cast<size_t>(c)] == pair) return true;
  return false;
}

// Keeps the kMaxGuardPairs smallest keys offered, sorted ascending (insertion into a tiny array).
void offerGuardPair(Workspace& workspace, const SpherePair& pair, double key) {
  const int count = workspace.guard_pair_count;
  if (count == kMaxGuardPairs && !(key < workspace.guard_keys[kMaxGuardPairs - 1])) return;
  int slot = count < kMaxGuardPairs ? count : kMaxGuardPairs - 1;
  while (slot > 0 && workspace.guard_keys[static_cast<size_t>(slot - 1)] > key) {
    workspace.guard_keys[static_cast<size_t>(slot)] = workspace.guard_keys[static_cast<size_t>(slot - 1)];
    workspace.guard_pairs[static_cast<size_t>(slot)] = workspace.guard_pairs[static_cast<size_t>(slot - 1)];
    --slot;
  }
  workspace.guard_keys[static_cast<size_t>(slot)] = key;
  workspace.guard_pairs[static_cast<size_t>(slot)] = pair;
  if (count < kMaxGuardPairs) workspace.guard_pair_count = count + 1;
}

}  // namespace

void updateGroupCenters(const ControllerModel& model, Workspace& workspace) {
  for (size_t g = 0; g < model.groups().size(); ++g) {
    const SphereGroup& group = model.groups()[g];
    const auto column = static_cast<Eigen::Index>(g);
    if (group.arm == kBodyArm) {
      workspace.group_centers.col(column) = group.center;
      workspace.group_starts.col(column) = group.axis_start;
      workspace.group_ends.col(column) = group.axis_end;
      continue;
    }
    const Eigen::Isometry3d& frame =
        workspace.arms[static_cast<size_t>(group.arm)].pose.frames[static_cast<size_t>(group.frame)];
    workspace.group_centers.col(column) = frame * group.center;
    workspace.group_starts.col(column) = frame * group.axis_start;
    workspace.group_ends.col(column) = frame * group.axis_end;
  }
}

double groupCapsuleGapBound(const ControllerModel& model, const Workspace& workspace, int group_a, int group_b) {
  const double axes = std::sqrt(segmentSegmentDistance2(workspace.group_starts.col(group_a), workspace.group_ends.col(group_a),
                                                        workspace.group_starts.col(group_b), workspace.group_ends.col(group_b)));
  return axes - groupOf(model, group_a).capsule_radius - groupOf(model, group_b).capsule_radius;
}

void updateBlockGaps(const ControllerModel& model, Workspace& workspace) {
  const auto& blocks = model.blocks();
  const Eigen::Matrix3Xd& centers = workspace.group_centers;
  double nearest_bound = std::numeric_limits<double>::infinity();
  workspace.nearest_block = 0;
  for (size_t b = 0; b < blocks.size(); ++b) {
    const auto index = static_cast<Eigen::Index>(b);
    const double gap = (centers.col(blocks[b].group_a) - centers.col(blocks[b].group_b)).norm() - blocks[b].radius_sum;
    workspace.block_gaps[index] = gap;
    workspace.block_capsule_gaps[index] = std::numeric_limits<double>::quiet_NaN();
    if (gap * blocks[b].min_weight < nearest_bound) {
      nearest_bound = gap * blocks[b].min_weight;
      workspace.nearest_block = static_cast<int>(b);
    }
  }
}

double blockCapsuleGap(const ControllerModel& model, Workspace& workspace, int index, double sphere_gap) {
  double& capsule_gap = workspace.block_capsule_gaps[index];
  if (std::isnan(capsule_gap)) {
    const PairBlock& block = model.blocks()[static_cast<size_t>(index)];
    capsule_gap = groupCapsuleGapBound(model, workspace, block.group_a, block.group_b);
  }
  return std::max(sphere_gap, capsule_gap);
}

Eigen::Vector3d pairCenterA(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair) {
  (void)model;
  return workspace.arms[static_cast<size_t>(pair.arm_a)].centers.col(pair.sphere_a);
}

Eigen::Vector3d pairCenterB(const ControllerModel& model, const Workspace& workspace, const SpherePair& pair) {
  if (pair.arm_b == kBodyArm) return model.body()[static_cast<size_t>(pair.sphere_b)].center;
  return workspace.arms[static_cast<size_t>(pair.arm_b)].centers.col(pair.sphere_b);
}

namespace {

constexpr double kBoundTolerance = 1e-12;

// β with its pair's index in pairs(): candidates compare by (β, index), so that equal β
// resolve to the lowest index whatever order the blocks are visited in.
struct RankedBeta {
  double beta = std::numeric_limits<double>::infinity();
  int index = std::numeric_limits<int>::max();
  bool operator<(const RankedBeta& other) const {
    return beta < other.beta || (beta == other.beta && index < other.index);
  }
};

// The search's running state: the best candidates found so far.
struct ClosestSearch {
  ClosestPair result;
  RankedBeta best, cross;
  std::array<RankedBeta, kArmCount> elbow;
  std::array<int, ClosestPair::kNearPairs> near_index{};
  bool track_elbows = false;

  // Keeps the kNearPairs smallest β below 1, sorted ascending (insertion into a tiny array).
  void offerNear(const SpherePair& pair, RankedBeta ranked) {
    int at = result.near_count;
    if (at == ClosestPair::kNearPairs) {
      if (!(ranked < RankedBeta{result.near_beta[ClosestPair::kNearPairs - 1],
                                near_index[ClosestPair::kNearPairs - 1]}))
        return;
      --at;
    } else {
      ++result.near_count;
    }
    for (; at > 0 && ranked < RankedBeta{result.near_beta[static_cast<size_t>(at - 1)],
                                         near_index[static_cast<size_t>(at - 1)]};
         --at) {
      result.near[static_cast<size_t>(at)] = result.near[static_cast<size_t>(at - 1)];
      result.near_beta[static_cast<size_t>(at)] = result.near_beta[static_cast<size_t>(at - 1)];
      near_index[static_cast<size_t>(at)] = near_index[static_cast<size_t>(at - 1)];
    }
    result.near[static_cast<size_t>(at)] = pair;
    result.near_beta[static_cast<size_t>(at)] = ranked.beta;
    near_index[static_cast<size_t>(at)] = ranked.index;
  }

  void offerElbow(int arm, const SpherePair& pair, RankedBeta ranked) {
    if (!(ranked < elbow[static_cast<size_t>(arm)])) return;
    elbow[static_cast<size_t>(arm)] = ranked;
    result.elbow_beta[static_cast<size_t>(arm)] = ranked.beta;
    result.elbow_pair[static_cast<size_t>(arm)] = pair;
  }

  // Below what β a pair of `block` could still change the result: the largest of the
  // thresholds it competes for (each at most 1, since only β < 1 is reported exactly).
  double limitFor(const ControllerModel& model, PairKind kind) const {
    double limit = result.near_count == ClosestPair::kNearPairs ? result.near_beta[ClosestPair::kNearPairs - 1] : 1.0;
    if (kind == PairKind::Cross) {
      limit = std::max(limit, std::min(cross.beta, 1.0));
      if (track_elbows)
        limit = std::max({limit, std::min(elbow[kLeft].beta, 1.0), std::min(elbow[kRight].beta, 1.0)});
    } else if (track_elbows && model.armCount() == 1 && kind == PairKind::Body) {
      limit = std::max(limit, std::min(elbow[kLeft].beta, 1.0));
    }
    return limit;
  }
};

bool movableByNullSpace(const ControllerModel& model, int arm, int sphere) {
  const int frame = model.arm(arm).spheres[static_cast<size_t>(sphere)].frame;
  return frame > 0 && frame < model.dof(arm);
}

// The centers of one side of a block: an arm's (this tick's) or the body's.
const Eigen::Matrix3Xd& sideCenters(const Workspace& workspace, int arm) {
  return arm == kBodyArm ? workspace.body_centers : workspace.arms[static_cast<size_t>(arm)].centers;
}

// Every pair of `block` whose β can be below `limit` offered to the search. The broad
// phase's sphere level skips spheres far from the other group; a pair is skipped on its
// squared distance alone when β < limit ⟺ d < radius_sum + limit·margin_sum fails (a hair of
// tolerance keeps every pair whose computed β could reach the limit), so most far pairs
// cost no square root. The limit tightens as better pairs are found.
void evaluateBlock(const ControllerModel& model, Workspace& workspace, const PairBlock& block, double limit,
                   ClosestSearch& search) {
  const bool cross = block.kind == PairKind::Cross;
  const bool lone_arm_body = model.armCount() == 1 && block.kind == PairKind::Body;
  const SphereGroup& group_a = groupOf(model, block.group_a);
  const SphereGroup& group_b = groupOf(model, block.group_b);
  const bool sphere_level = std::isfinite(limit) && sphereLevelPays(group_a, group_b);
  if (sphere_level) {
    // A sphere whose gap to the other group's capsule already puts β above the limit.
    auto far = [&](int, double gap) { return gap * block.min_weight > limit; };
    markSafeSpheres(model, workspace, group_a, block.group_b, far);
    markSafeSpheres(model, workspace, group_b, block.group_a, far);
  }
  const Eigen::Matrix3Xd& centers_a = sideCenters(workspace, group_a.arm);
  const Eigen::Matrix3Xd& centers_b = sideCenters(workspace, group_b.arm);
  for (int p = block.begin; p < block.end; ++p) {
    const EvaluatedPair& pair = model.pairs()[static_cast<size_t>(p)];
    if (sphere_level && pairMarkedSafe(workspace, pair.pair)) continue;
    const Eigen::Vector3d difference = centers_a.col(pair.pair.sphere_a) - centers_b.col(pair.pair.sphere_b);
    const double squared = difference.squaredNorm();
    if (std::isfinite(limit)) {
      const double within = pair.radius_sum + limit * pair.margin_sum;
      if (!(within > 0.0) || squared > within * within * (1.0 + 1e-9)) continue;
    }
    const RankedBeta ranked{(std::sqrt(squared) - pair.radius_sum) * pair.weight, p};
    if (ranked.beta < 1.0) search.offerNear(pair.pair, ranked);
    if (ranked < search.best) {
      search.best = ranked;
      search.result.pair = pair.pair;
    }
    if (cross && ranked < search.cross) {
      search.cross = ranked;
      search.result.cross_pair = pair.pair;
    }
    if (search.track_elbows) {
      // A one-arm robot's elbow moves away from the body (there is no other arm).
      if (lone_arm_body && movableByNullSpace(model, kLeft, pair.pair.sphere_a))
        search.offerElbow(kLeft, pair.pair, ranked);
      if (cross) {
        if (movableByNullSpace(model, kLeft, pair.pair.sphere_a)) search.offerElbow(kLeft, pair.pair, ranked);
        if (movableByNullSpace(model, kRight, pair.pair.sphere_b)) search.offerElbow(kRight, pair.pair, ranked);
      }
    }
    if (std::isfinite(limit)) limit = std::min(limit, search.limitFor(model, block.kind));
  }
}

}  // namespace

// The nearest block (smallest bound) is evaluated first and in full: it names the closest
// pair even when nothing is within a repulsion zone, and it seeds the thresholds that let
// the other blocks be skipped once the kNearPairs smallest β (and the cross and elbow minima)
// are known to lie below anything they can hold.
ClosestPair findClosestPair(const ControllerModel& model, Workspace& workspace) {
  ClosestSearch search;
  search.track_elbows = model.parameters().nullspace;
  const auto& blocks = model.blocks();
  if (blocks.empty()) return search.result;
  // The bounding spheres' bounds of every block picked the one to start from (updateBlockGaps);
  // a block they do not rule out is tried against its capsules before its pairs.
  const int nearest = workspace.nearest_block;
  evaluateBlock(model, workspace, blocks[static_cast<size_t>(nearest)], std::numeric_limits<double>::infinity(), search);
  // The threshold of each kind of block, computed again only after a block's pairs were offered.
  // A bound equals its pair's β for one-sphere groups, to rounding: skip only clearly above.
  std::array<double, 3> limits{};
  auto refreshLimits = [&] {
    for (const PairKind kind : {PairKind::Cross, PairKind::IntraArm, PairKind::Body})
      limits[static_cast<size_t>(kind)] = search.limitFor(model, kind) + kBoundTolerance;
  };
  refreshLimits();
  // Blocks left out keep the result a lower bound: their bounds are ≥ what they were compared with.
  double skipped_bound = std::numeric_limits<double>::infinity();
  double skipped_cross_bound = std::numeric_limits<double>::infinity();
  const double* sphere_gaps = workspace.block_gaps.data();
  for (int b = 0; b < static_cast<int>(blocks.size()); ++b) {
    if (b == nearest) continue;
    const PairBlock& block = blocks[static_cast<size_t>(b)];
    const double limit = limits[static_cast<size_t>(block.kind)];
    double bound = sphere_gaps[b] * block.min_weight;
    if (!(bound > limit)) bound = blockCapsuleGap(model, workspace, b, sphere_gaps[b]) * block.min_weight;
    if (!(bound > limit)) {
      evaluateBlock(model, workspace, block, limit, search);
      refreshLimits();
      continue;
    }
    skipped_bound = std::min(skipped_bound, bound);
    if (block.kind == PairKind::Cross) skipped_cross_bound = std::min(skipped_cross_bound, bound);
  }
  ClosestPair& closest = search.result;
  closest.beta = std::min(search.best.beta, skipped_bound);
  closest.cross_beta = std::min(search.cross.beta, skipped_cross_bound);
  return closest;
}

void computeArmMotion(const ModelArm& arm, const kin::ChainPose& pose, const JointVector& qdot, ArmMotion& motion) {
  motion.angular[0].setZero();
  motion.linear[0].setZero();
  motion.travel[0] = 0.0;
  for (int k = 0; k < arm.chain.dof(); ++k) {
    const auto next = static_cast<size_t>(k) + 1;
    const Eigen::Vector3d axis = pose.axes.col(k);
    motion.angular[next] = motion.angular[next - 1];
    motion.linear[next] = motion.linear[next - 1];
    if (arm.prismatic[static_cast<size_t>(k)]) {
      motion.linear[next] += qdot[k] * axis;
    } else {
      // ω × (p − o) = ω × p − ω × o: the field's linear part at the root origin.
      motion.angular[next] += qdot[k] * axis;
      motion.linear[next] -= qdot[k] * pose.moments.col(k);
    }
    motion.travel[next] = motion.travel[next - 1] + std::abs(qdot[k]);
  }
}

namespace {

// A sphere's velocity and curvature factor under the command in arms[·].motion, computed
// once per scan, and only for the spheres the broad phase does not rule out.
void ensureSphereMotion(const ControllerModel& model, Workspace& workspace, int arm_index, int sphere) {
  ArmWorkspace& arm = workspace.arms[static_cast<size_t>(arm_index)];
  if (arm.sphere_motion_stamps[sphere] == workspace.scan_stamp) return;
  arm.sphere_motion_stamps[sphere] = workspace.scan_stamp;
  const ModelSphere& model_sphere = model.arm(arm_index).spheres[static_cast<size_t>(sphere)];
  const auto frame = static_cast<size_t>(model_sphere.frame);
  arm.sphere_velocities.col(sphere) = arm.motion.linear[frame] + arm.motion.angular[frame].cross(arm.centers.col(sphere));
  arm.sphere_curvatures[sphere] = model_sphere.reach * arm.motion.travel[frame] * arm.motion.travel[frame];
}

// pairOutlook from the per-sphere caches.
PairOutlook cachedOutlook(const ControllerModel& model, Workspace& workspace, const EvaluatedPair& evaluated,
                          double half_horizon2, double clearance) {
  const SpherePair& pair = evaluated.pair;
  ensureSphereMotion(model, workspace, pair.arm_a, pair.sphere_a);
  if (pair.arm_b != kBodyArm) ensureSphereMotion(model, workspace, pair.arm_b, pair.sphere_b);
  const ArmWorkspace& arm_a = workspace.arms[static_cast<size_t>(pair.arm_a)];
  Eigen::Vector3d difference = arm_a.centers.col(pair.sphere_a);
  Eigen::Vector3d relative = arm_a.sphere_velocities.col(pair.sphere_a);
  double curvature = arm_a.sphere_curvatures[pair.sphere_a];
  if (pair.arm_b == kBodyArm) {
    difference -= model.body()[static_cast<size_t>(pair.sphere_b)].center;
  } else {
    const ArmWorkspace& arm_b = workspace.arms[static_cast<size_t>(pair.arm_b)];
    difference -= arm_b.centers.col(pair.sphere_b);
    relative -= arm_b.sphere_velocities.col(pair.sphere_b);
    curvature += arm_b.sphere_curvatures[pair.sphere_b];
  }
  PairOutlook outlook;
  const double distance = difference.norm();
  outlook.normal = distance > 1e-9 ? Eigen::Vector3d(difference / distance) : model.fallbackDirection();
  outlook.gap = distance - evaluated.radius_sum - clearance;
  outlook.rate = outlook.normal.dot(relative);
  outlook.curvature = half_horizon2 * curvature;
  return outlook;
}

}  // namespace

ScanResult scanGuardPairs(const ControllerModel& model, Workspace& workspace, ScanPurpose purpose) {
  updateGroupMotionBounds(model, workspace);
  ++workspace.scan_stamp;  // the spheres' motions of the last scan are stale
  const auto& parameters = model.parameters();
  const double gain = model.options().guard_gain;
  const double horizon = workspace.guard.horizon;  // the tick's (braking) horizon
  const double clearance = parameters.guard_clearance;
  const bool select = purpose == ScanPurpose::Select;
  const double half_horizon2 = 0.5 * horizon * horizon;
  const double inverse_gain = gain > 0.0 ? 1.0 / gain : 0.0;
  if (select) workspace.guard_pair_count = 0;
  ScanResult result;
  // Per block, plain arrays and no branch but the skip: most blocks end at that comparison.
  const PairBlock* blocks = model.blocks().data();
  const int block_count = static_cast<int>(model.blocks().size());
  const double* group_closing = workspace.group_closing.data();
  const double* sphere_gaps = workspace.block_gaps.data();
  const double no_gain_need = gain > 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  const double guard_zone = parameters.beta_guard;
  for (int index = 0; index < block_count; ++index) {
    const PairBlock& block = blocks[index];
    // Broad phase: every pair of the block has g ≥ bound_gap, ḋ ≥ −(U_a + U_b), E ≤ E_a + E_b,
    // so all keep the promise (and, for Select, stay out of the guard zone) when bound_gap > 0,
    // k·bound_gap ≥ closing and (Select) bound_gap − closing ≥ β_guard/w_min: when the block's
    // gap bound (this tick's, shared by every scan) is above c + need.
    const double closing = group_closing[block.group_a] + group_closing[block.group_b];
    double need = closing * inverse_gain + no_gain_need;  // closing/k, or +inf without a gain
    if (select) need = std::max(need, closing + guard_zone * block.inverse_min_weight);
    const double margin = clearance + std::max(need, 0.0);
    if (sphere_gaps[index] > margin) continue;
    if (blockCapsuleGap(model, workspace, index, sphere_gaps[index]) > margin) continue;
    const SphereGroup& group_a = groupOf(model, block.group_a);
    const SphereGroup& group_b = groupOf(model, block.group_b);
    const bool sphere_level = sphereLevelPays(group_a, group_b);
    if (sphere_level) {
      // The same test, one sphere against the other group: its speed and curvature term
      // instead of its group's.
      auto markAgainst = [&](const SphereGroup& group, int other) {
        const double other_closing = workspace.group_closing[other];
        markSafeSpheres(model, workspace, group, other, [&](int sphere, double gap) {
          double closing = other_closing;
          if (group.arm != kBodyArm) {
            ensureSphereMotion(model, workspace, group.arm, sphere);
            const ArmWorkspace& arm = workspace.arms[static_cast<size_t>(group.arm)];
            closing += horizon * arm.sphere_velocities.col(sphere).norm() + half_horizon2 * arm.sphere_curvatures[sphere];
          }
          gap -= clearance;
          return gap > 0.0 && gain * gap - closing >= 0.0 &&
                 (!select || (gap - closing) * block.min_weight >= parameters.beta_guard);
        });
      };
      markAgainst(group_a, block.group_b);
      markAgainst(group_b, block.group_a);
    }
    for (int p = block.begin; p < block.end; ++p) {
      const EvaluatedPair& pair = model.pairs()[static_cast<size_t>(p)];
      if (sphere_level && pairMarkedSafe(workspace, pair.pair)) continue;
      const PairOutlook outlook = cachedOutlook(model, workspace, pair, half_horizon2, clearance);
      ++result.pairs_checked;
      const double slack = guardSlack(gain, outlook.gap, horizon, outlook.rate, outlook.curvature);
      const bool violated = !(slack >= 0.0);
      result.violations += violated;
      if (select) {
        const double worst = outlook.worstGap(horizon);
        if (violated)
          offerGuardPair(workspace, pair.pair, slack);
        else if (worst * pair.weight < parameters.beta_guard)
          offerGuardPair(workspace, pair.pair, worst);
      } else if (violated && purpose == ScanPurpose::Check) {
        return result;
      } else if (violated) {
        if (!isGuarded(workspace, pair.pair) && workspace.guard_pair_count < kMaxGuardPairs) {
          workspace.guard_pairs[static_cast<size_t>(workspace.guard_pair_count)] = pair.pair;
          workspace.guard_keys[static_cast<size_t>(workspace.guard_pair_count)] = slack;
          ++workspace.guard_pair_count;
          ++result.added;
        }
        result.scale = std::min(
            result.scale, guardAdmissibleScale(gain, outlook.gap, horizon, outlook.rate, outlook.curvature));
      }
    }
  }
  return result;
}

}  // namespace sg::runtime
