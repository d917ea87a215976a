#include "sphereguard/runtime/yielding.h"

#include <algorithm>
#include <cmath>

#include "sphereguard/runtime/joint_limits.h"

namespace sg::runtime {
namespace {

// A point of the path counts as reached within this joint distance [rad or m].
constexpr double kPathPointReached = 2e-3;
// [m/s] a retreat that opens the blocking pair's gap slower than this does not free it.
constexpr double kFreeingRate = 1e-3;

void pushPathPoint(ArmMemory& memory, const JointVector& q) {
  const int capacity = static_cast<int>(memory.path.cols());
  if (memory.path_size == capacity) {
    memory.path_first = (memory.path_first + 1) % capacity;  // drop the oldest
    --memory.path_size;
  }
  memory.path.col((memory.path_first + memory.path_size) % capacity) = q;
  ++memory.path_size;
}

void forgetArm(ArmMemory& memory) {
  memory.path_first = 0;
  memory.path_size = 0;
  memory.has_previous = false;
  memory.progress = 0;
  memory.blocked = false;
}

// Joint velocity back along the recorded path at the retreat speed (tool speed yield_speed);
// `pop` drops the points already reached or passed. Returns false when the path is used up.
//
// The motion follows the path's direction, from the newest remaining point to the one before
// it, not the way back onto the path: the guard and the repulsion carry a retreating arm off
// its path, away from the other arm, and heading for the point itself would steer it back
// toward what pushed it (the retreat and the guard then fight, and the tool moves back and
// forth). Only toward the last point, the path's start, does it head for the point, and never
// past it within a tick.
bool velocityAlongPath(const ControllerModel& model, Workspace& workspace, int arm, const JointVector& q, bool pop,
                       JointVector& qdot) {
  ArmMemory& memory = workspace.memory[static_cast<size_t>(arm)];
  const int dof = model.dof(arm);
  qdot.setZero(dof);
  int size = memory.path_size;
  const int capacity = static_cast<int>(memory.path.cols());
  auto point = [&](int index) { return memory.path.col((memory.path_first + index) % capacity).head(dof); };
  while (size > 0) {
    const auto newest = point(size - 1);
    const bool reached = dof == 0 || (newest - q).cwiseAbs().maxCoeff() < kPathPointReached;
    // Passed: beyond the point along the path's next stretch (toward the point before it).
    // Something else (the guard, the repulsion) carried the arm past it, and heading back to
    // it would turn the retreat into an advance.
    const bool passed = !reached && size >= 2 && (q - newest).dot(point(size - 2) - newest) >= 0.0;
    if (!reached && !passed) break;
    --size;
  }
  if (pop) memory.path_size = size;
  if (size == 0) return false;
  const bool last = size == 1;
  const JointVector step = last ? JointVector(point(0) - q) : JointVector(point(size - 2) - point(size - 1));
  const double tool_step = (workspace.arms[static_cast<size_t>(arm)].tip_jacobian.topRows<3>() * step).norm();
  const double dt = model.dt();
  double factor = tool_step > 1e-9 ? model.parameters().yield_speed / tool_step : (last ? 1.0 / dt : 0.0);
  if (last) factor = std::min(factor, 1.0 / dt);  // reach the path's start, do not pass it
  qdot = factor * step;
  return true;
}

// Opening rate of the blocking pair's gap if `arm` retreats (0 when it cannot).
double retreatOpening(const ControllerModel& model, Workspace& workspace, int arm, const Input& input,
                      const SpherePair& pair) {
  JointVector qdot;
  if (!velocityAlongPath(model, workspace, arm, input.arms[static_cast<size_t>(arm)].q, false, qdot)) return 0.0;
  const bool side_a = pair.arm_a == arm;
  if (!side_a && pair.arm_b != arm) return 0.0;
  const int sphere = side_a ? pair.sphere_a : pair.sphere_b;
  const ModelSphere& model_sphere = model.arm(arm).spheres[static_cast<size_t>(sphere)];
  ArmWorkspace& arm_workspace = workspace.arms[static_cast<size_t>(arm)];
  computeArmMotion(model.arm(arm), arm_workspace.pose, qdot, arm_workspace.motion);
  const Eigen::Vector3d a = pairCenterA(model, workspace, pair);
  const Eigen::Vector3d b = pairCenterB(model, workspace, pair);
  const Eigen::Vector3d normal = (a - b).normalized();  // from b to a
  const Eigen::Vector3d velocity =
      arm_workspace.motion.pointVelocity(model_sphere.frame, side_a ? a : b);
  return side_a ? normal.dot(velocity) : -normal.dot(velocity);
}

int chooseYielder(const ControllerModel& model, Workspace& workspace, const Input& input, const ClosestPair& closest) {
  const ArmMemory& left = workspace.memory[kLeft];
  const ArmMemory& right = workspace.memory[kRight];
  // An arm resting at its goal in the way of a moving one makes room.
  if (left.idle != right.idle) return left.idle ? kLeft : kRight;
  const int fixed = model.yieldArm();
  switch (model.parameters().yield_rule) {
    case config::YieldRule::Priority: return fixed;
    case config::YieldRule::NearerTarget: {
      const double l = input.arms[kLeft].goal_distance, r = input.arms[kRight].goal_distance;
      if (!std::isfinite(l) || !std::isfinite(r) || l == r) return fixed;
      return l < r ? kLeft : kRight;
    }
    case config::YieldRule::FreesSooner: {
      const double l = retreatOpening(model, workspace, kLeft, input, closest.cross_pair);
      const double r = retreatOpening(model, workspace, kRight, input, closest.cross_pair);
      if (!(std::max(l, r) > 0.0) || l == r) return fixed;
      return l > r ? kLeft : kRight;
    }
  }
  return fixed;
}

void endYield(YieldMemory& yield) {
  yield.phase = YieldPhase::Free;
  yield.yielder = -1;
  yield.blocked_ticks = 0;
  yield.phase_ticks = 0;
  yield.hold_ticks = 0;
}

}  // namespace

void observeArms(const ControllerModel& model, Workspace& workspace, const Input& input) {
  const double dt = model.dt();
  const RuntimeOptions& options = model.options();
  const double smoothing = std::min(1.0, dt / options.progress_window);
  for (int a = 0; a < kArmCount; ++a) {
    ArmMemory& memory = workspace.memory[static_cast<size_t>(a)];
    const ModelArm& arm = model.arm(a);
    const JointVector& q = input.arms[static_cast<size_t>(a)].q;
    const Eigen::Vector3d tip = workspace.arms[static_cast<size_t>(a)].pose.tip.translation();
    const Eigen::Vector3d planned = input.arms[static_cast<size_t>(a)].twist.head<3>();
    if (memory.has_previous) {
      // A jump no command of ours could have made (the robot was moved, or the loop restarted):
      // the recorded path and the yielding state no longer describe this motion.
      const double allowed = (2 + options.late_ticks) * dt;
      if (q.size() > 0 && ((q - memory.previous_q).cwiseAbs() - allowed * arm.max_velocity).maxCoeff() > 1e-9) {
        forgetArm(memory);
        endYield(workspace.yield);
        workspace.guard_correction.setZero();  // made for another posture
      }
    }
    memory.planned_speed = planned.norm();
    // What the plan alone would make of this tick within the joint limits. An arm that its own
    // limits hold back is not blocked by the other one: if it cannot get anywhere on its plan,
    // it counts as idle like one at its goal.
    const ArmWorkspace& arm_workspace = workspace.arms[static_cast<size_t>(a)];
    JointVector reachable = arm_workspace.qdot_plan;
    clampToBox(reachable, arm_workspace.box_lower, arm_workspace.box_upper);
    const double expected =
        memory.planned_speed > 0.0
            ? (arm_workspace.tip_jacobian.topRows<3>() * reachable).dot(planned) / memory.planned_speed
            : 0.0;
    const double goal_distance = input.arms[static_cast<size_t>(a)].goal_distance;
    memory.idle = memory.planned_speed < options.idle_speed || expected < options.idle_speed ||
                  (std::isfinite(goal_distance) && goal_distance < options.arrival_distance);
    if (memory.has_previous) {
      const double progress = (tip - memory.previous_tip).dot(memory.previous_direction) / dt;
      memory.progress += smoothing * (progress - memory.progress);
    } else {
      memory.progress = memory.planned_speed;  // no evidence of a block yet
    }
    memory.blocked = !memory.idle && memory.progress < options.progress_fraction * expected;
    memory.previous_q = q;
    memory.previous_tip = tip;
    memory.previous_direction = memory.idle ? Eigen::Vector3d::Zero() : Eigen::Vector3d(planned / memory.planned_speed);
    memory.has_previous = true;
  }
}

int updateYielding(const ControllerModel& model, Workspace& workspace, const Input& input, const ClosestPair& closest) {
  YieldMemory& yield = workspace.yield;
  const auto& parameters = model.parameters();
  if (parameters.mode != config::ControllerMode::Guarded || !parameters.yielding) {
    endYield(yield);
    return -1;
  }
  const int after_ticks = std::max(1, static_cast<int>(std::lround(parameters.yield_after * parameters.rate_hz)));
  const bool interacting = closest.cross_beta < 1.0;
  const ArmMemory& left = workspace.memory[kLeft];
  const ArmMemory& right = workspace.memory[kRight];

  if (yield.phase == YieldPhase::Free) {
    // A conflict ends when the arms have not interacted for a block time; only then may the
    // yield episodes it used up start again (an episode that freed nobody would otherwise
    // repeat every block time, each a back-and-forth of both arms).
    yield.apart_ticks = interacting ? 0 : yield.apart_ticks + 1;
    if (yield.apart_ticks >= after_ticks) yield.conflict_episodes = 0;
    const int cap = model.options().yield_episodes;
    if (cap > 0 && yield.conflict_episodes >= cap) return -1;
    const bool someone_wants_to_move = !left.idle || !right.idle;
    const bool nobody_progresses = (left.idle || left.blocked) && (right.idle || right.blocked);
    yield.blocked_ticks = interacting && someone_wants_to_move && nobody_progresses ? yield.blocked_ticks + 1 : 0;
    if (yield.blocked_ticks < after_ticks) return -1;
    // The chosen arm yields only if backing off along its path opens the blocking pair (a
    // pair on the other arm's shoulder is not freed by this arm's hand retreating); else the
    // other arm, if it can; else nobody.
    int yielder = chooseYielder(model, workspace, input, closest);
    auto frees = [&](int arm) { return retreatOpening(model, workspace, arm, input, closest.cross_pair) > kFreeingRate; };
    if (!frees(yielder)) yielder = 1 - yielder;
    if (!frees(yielder)) {
      yield.blocked_ticks = 0;
      return -1;
    }
    yield.phase = YieldPhase::Retreat;
    yield.yielder = yielder;
    yield.phase_ticks = 0;
    yield.blocked_ticks = 0;
    ++yield.episodes;
    ++yield.conflict_episodes;
    return yielder;
  }

  const int other = 1 - yield.yielder;
  const ArmMemory& passing = workspace.memory[static_cast<size_t>(other)];
  ++yield.phase_ticks;
  // The other arm has passed: it rests at its goal, or it has been out of reach for a block
  // time and is getting on. Resume (after at least one tick of yielding).
  yield.hold_ticks = yield.phase == YieldPhase::Hold ? yield.hold_ticks + 1 : 0;
  if ((passing.idle && yield.phase_ticks > 1) || (yield.hold_ticks >= after_ticks && !passing.blocked)) {
    endYield(yield);
    return -1;
  }
  // Give up after ten block times: the arms are not getting anywhere this way.
  if (yield.phase_ticks > 10 * after_ticks) {
    endYield(yield);
    return -1;
  }
  const bool path_left = workspace.memory[static_cast<size_t>(yield.yielder)].path_size > 0;
  // Back off while the arms still interact; wait once they do not.
  yield.phase = interacting && path_left ? YieldPhase::Retreat : YieldPhase::Hold;
  // The yielder cannot back off any further and the other is still blocked: swap roles.
  yield.blocked_ticks = !path_left && passing.blocked && interacting ? yield.blocked_ticks + 1 : 0;
  if (yield.blocked_ticks >= after_ticks) {
    if (passing.path_size > 0) {
      yield.yielder = other;
      yield.phase = YieldPhase::Retreat;
      yield.phase_ticks = 0;
      yield.blocked_ticks = 0;
      ++yield.episodes;
    } else {
      endYield(yield);
      return -1;
    }
  }
  return yield.yielder;
}

void retreatVelocity(const ControllerModel& model, Workspace& workspace, int arm, const JointVector& q,
                     JointVector& qdot) {
  if (workspace.yield.phase != YieldPhase::Retreat || !velocityAlongPath(model, workspace, arm, q, true, qdot))
    qdot.setZero(model.dof(arm));
}

void recordPaths(const ControllerModel& model, Workspace& workspace, const Input& input, int yielder) {
  const double spacing = model.options().history_spacing;
  for (int a = 0; a < kArmCount; ++a) {
    if (a == yielder) continue;
    ArmMemory& memory = workspace.memory[static_cast<size_t>(a)];
    const Eigen::Vector3d tip = workspace.arms[static_cast<size_t>(a)].pose.tip.translation();
    if (memory.path_size > 0 && (tip - memory.last_recorded_tip).norm() < spacing) continue;
    pushPathPoint(memory, input.arms[static_cast<size_t>(a)].q);
    memory.last_recorded_tip = tip;
  }
}

}  // namespace sg::runtime
