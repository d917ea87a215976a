#include "runtime/pair_scan.h"

#include <algorithm>
#include <cmath>

#include "runtime/formulas.h"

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

// Marks the spheres of `group` for which `is_safe(sphere, gap bound to the other group)` holds.
template <class IsSafe>
void markSafeSpheres(const ControllerModel& model, Workspace& workspace, const SphereGroup& group, int other_index,
                     IsSafe is_safe) {
  const SphereGroup& other = groupOf(model, other_index);
  const Eigen::Vector3d other_center = workspace.group_centers.col(other_index);
  auto& safe = workspace.sphere_safe[safeSlot(group.arm)];
  for (int m = 0; m < group.member_count; ++m) {
    const int sphere = model.groupMembers()[static_cast<size_t>(group.first_member + m)];
    const double gap = (memberCenter(model, workspace, group, sphere) - other_center).norm() -
                       memberRadius(model, group, sphere) - other.radius;
    safe[sphere] = is_safe(sphere, gap);
  }
}

bool pairMarkedSafe(const Workspace& workspace, const SpherePair& pair) {
  return workspace.sphere_safe[safeSlot(pair.arm_a)][pair.sphere_a] ||
         workspace.sphere_safe[safeSlot(pair.arm_b)][pair.sphere_b];
}

// Bounds of every group's sphere speeds and curvature terms under the command in
// workspace.arms[·].motion: a sphere of the group at p moves at V + Ω × p, and
// ‖p − C‖ ≤ spread, so its speed is at most ‖V + Ω × C‖ + ‖Ω‖·spread.
void updateGroupMotionBounds(const ControllerModel& model, Workspace& workspace) {
  const double horizon = workspace.guard.horizon;  // the tick's (braking) horizon
  for (size_t g = 0; g < model.groups().size(); ++g) {
    const SphereGroup& group = model.groups()[g];
    const auto index = static_cast<Eigen::Index>(g);
    if (group.arm == kBodyArm) {
      workspace.group_speeds[index] = 0.0;
      workspace.group_curvatures[index] = 0.0;
      continue;
    }
    const ArmMotion& motion = workspace.arms[static_cast<size_t>(group.arm)].motion;
    const auto frame = static_cast<size_t>(group.frame);
    const Eigen::Vector3d center = workspace.group_centers.col(index);
    workspace.group_speeds[index] =
        motion.pointVelocity(group.frame, center).norm() + motion.angular[frame].norm() * group.spread;
    const double travel = motion.travel[frame];
    workspace.group_curvatures[index] = 0.5 * horizon * horizon * group.reach * travel * travel;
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
    workspace.group_centers.col(static_cast<Eigen::Index>(g)) =
        group.arm == kBodyArm
            ? group.center
            : workspace.arms[static_cast<size_t>(group.arm)].pose.frames[static_cast<size_t>(group.frame)] * group.center;
  }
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

// Keeps the kNearPairs smallest β offered, sorted ascending (insertion into a tiny array).
void offerNearPair(ClosestPair& closest, const SpherePair& pair, double beta) {
  int at = closest.near_count;
  if (at == ClosestPair::kNearPairs) {
    if (!(beta < closest.near_beta[ClosestPair::kNearPairs - 1])) return;
    --at;
  } else {
    ++closest.near_count;
  }
  for (; at > 0 && beta < closest.near_beta[static_cast<size_t>(at - 1)]; --at) {
    closest.near[static_cast<size_t>(at)] = closest.near[static_cast<size_t>(at - 1)];
    closest.near_beta[static_cast<size_t>(at)] = closest.near_beta[static_cast<size_t>(at - 1)];
  }
  closest.near[static_cast<size_t>(at)] = pair;
  closest.near_beta[static_cast<size_t>(at)] = beta;
}

}  // namespace

ClosestPair findClosestPair(const ControllerModel& model, Workspace& workspace) {
  ClosestPair closest;
  // The skipped blocks with the smallest bounds (overall and among left/right blocks): their
  // bounds are ≥ 1, and they only matter when nothing evaluated comes below them.
  double skipped_bound = std::numeric_limits<double>::infinity();
  double second_skipped_bound = std::numeric_limits<double>::infinity();
  double skipped_cross_bound = std::numeric_limits<double>::infinity();
  const PairBlock* nearest_skipped = nullptr;
  auto evaluate = [&](const PairBlock& block) {
    const bool cross = block.kind == PairKind::Cross;
    const bool lone_arm_body = model.armCount() == 1 && block.kind == PairKind::Body;
    const SphereGroup& group_a = groupOf(model, block.group_a);
    const SphereGroup& group_b = groupOf(model, block.group_b);
    const bool sphere_level = sphereLevelPays(group_a, group_b);
    if (sphere_level) {
      // A sphere whose gap to the other group's bounding sphere already makes β ≥ 1.
      auto far = [&](int, double gap) { return gap * block.min_weight >= 1.0; };
      markSafeSpheres(model, workspace, group_a, block.group_b, far);
      markSafeSpheres(model, workspace, group_b, block.group_a, far);
    }
    for (int p = block.begin; p < block.end; ++p) {
      const EvaluatedPair& pair = model.pairs()[static_cast<size_t>(p)];
      if (sphere_level && pairMarkedSafe(workspace, pair.pair)) continue;
      const double beta = pairBeta(model, workspace, pair);
      if (beta < 1.0) offerNearPair(closest, pair.pair, beta);
      if (beta < closest.beta) {
        closest.beta = beta;
        closest.pair = pair.pair;
      }
      if (cross && beta < closest.cross_beta) {
        closest.cross_beta = beta;
        closest.cross_pair = pair.pair;
      }
      if (lone_arm_body) {
        // A one-arm robot's elbow moves away from the body (there is no other arm).
        const int frame = model.arm(kLeft).spheres[static_cast<size_t>(pair.pair.sphere_a)].frame;
        if (frame > 0 && frame < model.dof(kLeft) && beta < closest.elbow_beta[kLeft]) {
          closest.elbow_beta[kLeft] = beta;
          closest.elbow_pair[kLeft] = pair.pair;
        }
      }
      if (cross) {
        const int frame_left = model.arm(kLeft).spheres[static_cast<size_t>(pair.pair.sphere_a)].frame;
        const int frame_right = model.arm(kRight).spheres[static_cast<size_t>(pair.pair.sphere_b)].frame;
        if (frame_left > 0 && frame_left < model.dof(kLeft) && beta < closest.elbow_beta[kLeft]) {
          closest.elbow_beta[kLeft] = beta;
          closest.elbow_pair[kLeft] = pair.pair;
        }
        if (frame_right > 0 && frame_right < model.dof(kRight) && beta < closest.elbow_beta[kRight]) {
          closest.elbow_beta[kRight] = beta;
          closest.elbow_pair[kRight] = pair.pair;
        }
      }
    }
  };
  for (const PairBlock& block : model.blocks()) {
    const double bound = blockBetaBound(model, workspace, block);
    if (bound < 1.0) {
      evaluate(block);
      continue;
    }
    if (bound < skipped_bound) {
      second_skipped_bound = skipped_bound;
      skipped_bound = bound;
      nearest_skipped = &block;
    } else {
      second_skipped_bound = std::min(second_skipped_bound, bound);
    }
    if (block.kind == PairKind::Cross) skipped_cross_bound = std::min(skipped_cross_bound, bound);
  }
  if (closest.beta >= skipped_bound && nearest_skipped != nullptr) {
    // Nothing in a repulsion zone: name the pair of the nearest block (its exact β), and keep
    // the result a lower bound over the blocks still skipped.
    evaluate(*nearest_skipped);
    closest.beta = std::min(closest.beta, second_skipped_bound);
    closest.cross_beta = std::min(closest.cross_beta, skipped_cross_bound);
    return closest;
  }
  closest.beta = std::min(closest.beta, skipped_bound);
  closest.cross_beta = std::min(closest.cross_beta, skipped_cross_bound);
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
    if (arm.chain.joints()[static_cast<size_t>(k)].type == kin::JointType::Prismatic) {
      motion.linear[next] += qdot[k] * axis;
    } else {
      // ω × (p − o) = ω × p − ω × o: the field's linear part at the root origin.
      motion.angular[next] += qdot[k] * axis;
      motion.linear[next] -= qdot[k] * axis.cross(pose.origins.col(k));
    }
    motion.travel[next] = motion.travel[next - 1] + std::abs(qdot[k]);
  }
}

namespace {

// Each sphere's velocity and curvature factor under the command in arms[·].motion, once per
// scan instead of once per pair.
void updateSphereMotions(const ControllerModel& model, Workspace& workspace) {
  for (int a = 0; a < kArmCount; ++a) {
    ArmWorkspace& arm = workspace.arms[static_cast<size_t>(a)];
    const auto& spheres = model.arm(a).spheres;
    for (size_t i = 0; i < spheres.size(); ++i) {
      const auto column = static_cast<Eigen::Index>(i);
      const auto frame = static_cast<size_t>(spheres[i].frame);
      arm.sphere_velocities.col(column) = arm.motion.linear[frame] + arm.motion.angular[frame].cross(arm.centers.col(column));
      arm.sphere_curvatures[column] = spheres[i].reach * arm.motion.travel[frame] * arm.motion.travel[frame];
    }
  }
}

// pairOutlook from the per-sphere caches.
PairOutlook cachedOutlook(const ControllerModel& model, const Workspace& workspace, const EvaluatedPair& evaluated,
                          double half_horizon2, double clearance) {
  const SpherePair& pair = evaluated.pair;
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
  updateSphereMotions(model, workspace);
  const auto& parameters = model.parameters();
  const double gain = model.options().guard_gain;
  const double horizon = workspace.guard.horizon;  // the tick's (braking) horizon
  const double clearance = parameters.guard_clearance;
  const bool select = purpose == ScanPurpose::Select;
  const double half_horizon2 = 0.5 * horizon * horizon;
  if (select) workspace.guard_pair_count = 0;
  ScanResult result;
  for (const PairBlock& block : model.blocks()) {
    const SphereGroup& group_a = groupOf(model, block.group_a);
    const SphereGroup& group_b = groupOf(model, block.group_b);
    // Broad phase: every pair of the block has g ≥ bound_gap, ḋ ≥ −(U_a + U_b), E ≤ E_a + E_b.
    const double bound_gap = (workspace.group_centers.col(block.group_a) - workspace.group_centers.col(block.group_b)).norm() -
                             group_a.radius - group_b.radius - clearance;
    const double closing = horizon * (workspace.group_speeds[block.group_a] + workspace.group_speeds[block.group_b]) +
                           workspace.group_curvatures[block.group_a] + workspace.group_curvatures[block.group_b];
    if (bound_gap > 0.0 && gain * bound_gap - closing >= 0.0 &&
        (!select || (bound_gap - closing) * block.min_weight >= parameters.beta_guard))
      continue;
    const bool sphere_level = sphereLevelPays(group_a, group_b);
    if (sphere_level) {
      // The same test, one sphere against the other group: its speed and curvature term
      // instead of its group's.
      auto markAgainst = [&](const SphereGroup& group, int other) {
        const double other_closing =
            horizon * workspace.group_speeds[other] + workspace.group_curvatures[other];
        markSafeSpheres(model, workspace, group, other, [&](int sphere, double gap) {
          double closing = other_closing;
          if (group.arm != kBodyArm) {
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
