#include "runtime/pair_scan.h"

#include <algorithm>
#include <cmath>

#include "runtime/formulas.h"

namespace sg::runtime {
namespace {

const SphereGroup& groupOf(const ControllerModel& model, int index) { return model.groups()[static_cast<size_t>(index)]; }

// Bounds of every group's sphere speeds and curvature terms under the command in
// workspace.arms[·].motion: a sphere of the group at p moves at V + Ω × p, and
// ‖p − C‖ ≤ spread, so its speed is at most ‖V + Ω × C‖ + ‖Ω‖·spread.
void updateGroupMotionBounds(const ControllerModel& model, Workspace& workspace) {
  const double horizon = model.horizon();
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

ClosestPair findClosestPair(const ControllerModel& model, const Workspace& workspace) {
  ClosestPair closest;
  // The skipped blocks with the smallest bounds (overall and among left/right blocks): their
  // bounds are ≥ 1, and they only matter when nothing evaluated comes below them.
  double skipped_bound = std::numeric_limits<double>::infinity();
  double second_skipped_bound = std::numeric_limits<double>::infinity();
  double skipped_cross_bound = std::numeric_limits<double>::infinity();
  const PairBlock* nearest_skipped = nullptr;
  auto evaluate = [&](const PairBlock& block) {
    const bool cross = block.kind == PairKind::Cross;
    for (int p = block.begin; p < block.end; ++p) {
      const EvaluatedPair& pair = model.pairs()[static_cast<size_t>(p)];
      const double beta = pairBeta(model, workspace, pair);
      if (beta < closest.beta) {
        closest.beta = beta;
        closest.pair = pair.pair;
      }
      if (cross && beta < closest.cross_beta) {
        closest.cross_beta = beta;
        closest.cross_pair = pair.pair;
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

PairOutlook pairOutlook(const ControllerModel& model, const Workspace& workspace, const EvaluatedPair& evaluated) {
  const SpherePair& pair = evaluated.pair;
  const double horizon = model.horizon();
  const Eigen::Vector3d a = pairCenterA(model, workspace, pair);
  const Eigen::Vector3d b = pairCenterB(model, workspace, pair);
  PairOutlook outlook;
  outlook.normal = repulsionDirection(a, b, model.fallbackDirection());
  outlook.gap = (a - b).norm() - evaluated.radius_sum - model.parameters().guard_clearance;
  const ModelSphere& sphere_a = model.arm(pair.arm_a).spheres[static_cast<size_t>(pair.sphere_a)];
  const ArmMotion& motion_a = workspace.arms[static_cast<size_t>(pair.arm_a)].motion;
  Eigen::Vector3d relative = motion_a.pointVelocity(sphere_a.frame, a);
  double curvature = sphere_a.reach * motion_a.travel[static_cast<size_t>(sphere_a.frame)] *
                     motion_a.travel[static_cast<size_t>(sphere_a.frame)];
  if (pair.arm_b != kBodyArm) {
    const ModelSphere& sphere_b = model.arm(pair.arm_b).spheres[static_cast<size_t>(pair.sphere_b)];
    const ArmMotion& motion_b = workspace.arms[static_cast<size_t>(pair.arm_b)].motion;
    relative -= motion_b.pointVelocity(sphere_b.frame, b);
    curvature += sphere_b.reach * motion_b.travel[static_cast<size_t>(sphere_b.frame)] *
                 motion_b.travel[static_cast<size_t>(sphere_b.frame)];
  }
  outlook.rate = outlook.normal.dot(relative);
  outlook.curvature = 0.5 * horizon * horizon * curvature;
  return outlook;
}

ScanResult scanGuardPairs(const ControllerModel& model, Workspace& workspace, ScanPurpose purpose) {
  updateGroupMotionBounds(model, workspace);
  const auto& parameters = model.parameters();
  const double gain = model.options().guard_gain;
  const double horizon = model.horizon();
  const double clearance = parameters.guard_clearance;
  const bool select = purpose == ScanPurpose::Select;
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
    for (int p = block.begin; p < block.end; ++p) {
      const EvaluatedPair& pair = model.pairs()[static_cast<size_t>(p)];
      const PairOutlook outlook = pairOutlook(model, workspace, pair);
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
