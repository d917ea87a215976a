#include "sphereguard/sim/scenario.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>

#include "sphereguard/common/error.h"
#include "sphereguard/runtime/segment_distance.h"
#include "sphereguard/sim/home_search.h"
#include "sphereguard/sim/sphere_gap.h"

namespace sg::sim {

ScenarioSet::ScenarioSet(const config::ControlModel& model, SimulationConfig config)
    : model_(&model), config_(std::move(config)) {
  if (model.arms.size() != 2)
    throw Error(ErrorKind::Arm, model.robot_name, "arms", "the simulation takes two arms (or one and the placeholder)");
  one_arm_ = config::isPaddedOneArm(model);
  std::array<std::optional<Eigen::VectorXd>, 2> configured;
  if (one_arm_) configured[1] = Eigen::VectorXd();  // the placeholder: no joints, nothing to search
  for (int a = 0; a < 2; ++a) {
    const auto& arm = model.arms[static_cast<size_t>(a)];
    if (config::isPlaceholderArm(arm)) continue;
    const kin::Chain& chain = arm.chain;
    auto it = config_.home.find(arm.name);
    if (it == config_.home.end()) continue;
    if (static_cast<int>(it->second.size()) != chain.dof())
      throw Error(ErrorKind::RobotConfig, "simulation", "home." + arm.name,
                  "has " + std::to_string(it->second.size()) + " values, the arm has " + std::to_string(chain.dof()) +
                      " joints");
    Eigen::VectorXd q(chain.dof());
    for (int k = 0; k < chain.dof(); ++k) q[k] = it->second[static_cast<size_t>(k)];
    configured[static_cast<size_t>(a)] = clampToLimits(chain, q);
  }
  if (configured[0] && configured[1]) {
    home_ = {*configured[0], *configured[1]};
    home_note_ = "configured (simulation.home)";
  } else {
    const HomeSearch search = searchHomePose(model, configured);
    home_ = search.home;
    home_note_ = search.note;
  }
  for (int a = 0; a < 2; ++a) {
    const kin::Chain& chain = model.arms[static_cast<size_t>(a)].chain;
    kin::ChainPose pose(chain.dof());
    chain.forward(home_[a], pose);
    home_tool_[a] = pose.tip;
  }
}

bool ScenarioSet::reachable(int arm, const Eigen::Vector3d& target) const { return driveAlone(arm, target, nullptr); }

bool ScenarioSet::driveAlone(int arm, const Eigen::Vector3d& target, const SphereGapEvaluator* body_check,
                             double* closest) const {
  const kin::Chain& chain = model_->arms[static_cast<size_t>(arm)].chain;
  PlannerGoal goal;
  goal.waypoints = {target};
  if (config_.hold_orientation) goal.orientation = home_tool_[arm].linear();
  NominalPlanner planner(goal, config_.planner);
  Eigen::VectorXd q = home_[arm];
  kin::ChainPose pose(chain.dof());
  Eigen::MatrixXd jacobian(6, chain.dof());
  const double dt = 1.0 / model_->controller.rate_hz;
  const double damping = model_->controller.damping;
  const kin::ChainPose placeholder(0);
  for (int tick = 0; tick * dt < config_.duration; ++tick) {
    chain.forward(q, pose);
    if (body_check && one_arm_) {
      // A one-arm robot: its spheres against the body and against each other.
      const double gap = body_check->evaluate(pose, placeholder).gap;
      if (closest) *closest = std::min(*closest, gap);
      if (gap < 0) return false;
    } else if (body_check && body_check->bodyGap(arm, pose) < 0) {
      return false;
    }
    if ((pose.tip.translation() - target).norm() < config_.planner.tolerance) return true;
    chain.tipJacobian(pose, jacobian);
    Twist twist = planner.plan(pose.tip);
    if (!goal.orientation) twist = positionOnlyTwist(chain, q, jacobian, twist.head<3>(), damping);
    Eigen::MatrixXd gram = jacobian * jacobian.transpose();
    gram.diagonal().array() += damping * damping;
    Eigen::VectorXd qdot = jacobian.transpose() * gram.ldlt().solve(twist);
    double worst = 1.0;
    for (int k = 0; k < chain.dof(); ++k) {
      const double limit = chain.joints()[static_cast<size_t>(k)].max_velocity;
      if (limit > 0) worst = std::max(worst, std::abs(qdot[k]) / limit);
    }
    q = clampToLimits(chain, q + qdot / worst * dt);
  }
  return false;
}

Scenario ScenarioSet::withTargets(std::string name, const Eigen::Vector3d& left, const Eigen::Vector3d& right) const {
  Scenario s;
  s.name = std::move(name);
  s.home = home_;
  s.goals[0].waypoints = {left};
  s.goals[1].waypoints = {right};
  if (config_.hold_orientation) {
    s.goals[0].orientation = home_tool_[0].linear();
    s.goals[1].orientation = home_tool_[1].linear();
  }
  return s;
}

void ScenarioSet::requireTwoArms(const std::string& scenario) const {
  if (one_arm_)
    throw Error(ErrorKind::Usage, "--scenario", scenario,
                "is a two-arm scenario; a one-arm robot has sweep, toward_body, random[:SEED] and random:SEED#INDEX");
}

void ScenarioSet::requireOneArm(const std::string& scenario) const {
  if (!one_arm_)
    throw Error(ErrorKind::Usage, "--scenario", scenario,
                "is a one-arm scenario; a two-arm robot has same_target, crossing[:1-3], random[:SEED] and "
                "random:SEED#INDEX");
}

Scenario ScenarioSet::sweep() const {
  requireOneArm("sweep");
  // From home to its mirror image across the root's x-z plane, the tool level: a side-to-side
  // sweep in front of the body (the arm's own reach decides how deep, see crossing()).
  const Eigen::Vector3d from = home_tool_[0].translation();
  Eigen::Vector3d target(from.x(), -from.y(), from.z());
  if (std::abs(from.y()) < 0.05) target.y() = from.y() + 0.3;  // home straight ahead: sweep to its left
  for (double fraction : {1.0, 0.75, 0.5, 0.35, 0.25}) {
    const Eigen::Vector3d t = from + fraction * (target - from);
    if (reachable(0, t)) return withTargets("sweep", t, home_tool_[1].translation());
  }
  return withTargets("sweep", target, home_tool_[1].translation());
}

Scenario ScenarioSet::towardBody() const {
  requireOneArm("toward_body");
  // The tool aimed at the body sphere (else the arm's own base) nearest to it: a path whose
  // end no controller may reach. The guard must stop the arm short of the body.
  const Eigen::Vector3d from = home_tool_[0].translation();
  Eigen::Vector3d target = model_->arms[0].chain.mount().translation();
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& b : model_->body)
    if ((b.center - from).norm() < nearest) {
      nearest = (b.center - from).norm();
      target = b.center;
    }
  return withTargets("toward_body", target, home_tool_[1].translation());
}

Scenario ScenarioSet::sameTarget() const {
  requireTwoArms("same_target");
  const Eigen::Vector3d target =
      config_.same_target.value_or(0.5 * (home_tool_[0].translation() + home_tool_[1].translation()));
  return withTargets("same_target", target, target);
}

int ScenarioSet::crossingVariants() const { return config_.crossing.empty() ? 3 : static_cast<int>(config_.crossing.size()); }

Scenario ScenarioSet::crossing(int variant) const {
  requireTwoArms("crossing:" + std::to_string(variant));
  if (variant < 1 || variant > crossingVariants())
    throw Error(ErrorKind::Usage, "--scenario", "crossing:" + std::to_string(variant),
                "variants are 1.." + std::to_string(crossingVariants()));
  const std::string name = "crossing:" + std::to_string(variant);
  if (!config_.crossing.empty()) {
    const auto& c = config_.crossing[static_cast<size_t>(variant) - 1];
    return withTargets(name, c.left, c.right);
  }
  const Eigen::Vector3d e0 = home_tool_[0].translation(), e1 = home_tool_[1].translation();
  const Eigen::Vector3d middle = 0.5 * (e0 + e1);
  Eigen::Vector3d across = e1 - e0;
  across = across.norm() > 1e-9 ? Eigen::Vector3d(across.normalized()) : Eigen::Vector3d(-Eigen::Vector3d::UnitY());
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ() * config_.crossing_offset;
  const double sign = variant == 1 ? 1.0 : variant == 2 ? -1.0 : 0.0;
  // Each arm aims past the middle onto the other's side; the variants pass above/below.
  // Arms that cannot reach that far (joint limits) get the deepest reachable target, found
  // by driving each arm alone: a scenario nobody can complete would measure nothing.
  Eigen::Vector3d left = middle + sign * up, right = middle - sign * up;
  for (double fraction : {1.0, 0.75, 0.5, 0.35, 0.25, 0.15, 0.1}) {
    const double depth = fraction * config_.crossing_depth;
    const Eigen::Vector3d l = middle + depth * across + sign * up, r = middle - depth * across - sign * up;
    if (reachable(0, l) && reachable(1, r)) {
      left = l;
      right = r;
      break;
    }
  }
  return withTargets(name, left, right);
}

// Draws per random scenario before giving up. On the demo robot (arms that reach only a few
// cm past the midline) about one draw in 10^4 conflicts and is free, so 50 000 draws left
// about one index in 200 without a scenario; a draw costs microseconds. The indices that
// were found within fewer draws are unchanged (each index has its own random stream).
constexpr int kMaxDraws = 2'000'000;

// A one-arm draw runs the nominal planner to the target (a millisecond or more), so a
// one-arm robot gives up sooner.
constexpr int kMaxOneArmDraws = 20'000;

Scenario ScenarioSet::randomOneArm(uint64_t seed, int index, std::mt19937_64& rng) const {
  const SphereGapEvaluator spheres(*model_);
  const kin::Chain& chain = model_->arms[0].chain;
  const kin::ChainPose placeholder(0);
  kin::ChainPose home_pose(chain.dof()), target_pose(chain.dof());
  chain.forward(home_[0], home_pose);
  const double clearance = config_.random.clearance;
  const std::string name = std::to_string(seed) + "#" + std::to_string(index);
  char numbers[320];
  const double home_gap = spheres.evaluate(home_pose, placeholder).gap;
  if (home_gap < clearance) {
    std::snprintf(numbers, sizeof numbers,
                  "the arm's spheres are %.1f mm from the body or from each other at home, below the %.1f mm", 1000 * home_gap,
                  1000 * clearance);
    throw Error(ErrorKind::Usage, "random scenario", name,
                std::string(numbers) + " every scenario needs (simulation.random.clearance): move the home pose "
                "(simulation.home) or lower the clearance");
  }
  long long target_close = 0, path_through = 0, too_far = 0;
  for (int attempt = 0; attempt < kMaxOneArmDraws; ++attempt) {
    const Eigen::VectorXd q = drawAround(chain, home_[0], config_.random.spread, rng);
    chain.forward(q, target_pose);
    if (spheres.evaluate(target_pose, placeholder).gap < clearance) {
      ++target_close;
      continue;
    }
    // The nominal path must pass the body (or the arm itself) within conflict_distance, and
    // not run into it: speed scaling keeps the path.
    double closest = std::numeric_limits<double>::infinity();
    if (!driveAlone(0, target_pose.tip.translation(), &spheres, &closest)) {
      ++path_through;
      continue;
    }
    if (closest > config_.random.conflict_distance) {
      ++too_far;
      continue;
    }
    Scenario s = withTargets("random:" + name, target_pose.tip.translation(), home_tool_[1].translation());
    if (config_.hold_orientation) s.goals[0].orientation = target_pose.tip.linear();
    return s;
  }
  std::snprintf(numbers, sizeof numbers,
                "%lld had targets whose spheres are closer than %.0f mm to the body or each other, %lld paths ran into "
                "them (or did not reach the target), %lld never came within %.0f mm of them",
                target_close, 1000 * clearance, path_through, too_far, 1000 * config_.random.conflict_distance);
  throw Error(ErrorKind::Usage, "random scenario", name,
              "no target whose path passes the body, collision-free, in " + std::to_string(kMaxOneArmDraws) + " draws: " +
                  numbers + " (raise simulation.random.conflict_distance or spread, or lower its clearance)");
}

Scenario ScenarioSet::random(uint64_t seed, int index) const {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(index) * 0xBF58476D1CE4E5B9ULL + 1);
  if (one_arm_) return randomOneArm(seed, index, rng);
  const SphereGapEvaluator spheres(*model_);
  std::array<kin::ChainPose, 2> home_pose, target_pose;
  for (int a = 0; a < 2; ++a) {
    const kin::Chain& chain = model_->arms[static_cast<size_t>(a)].chain;
    home_pose[a].resize(chain.dof());
    target_pose[a].resize(chain.dof());
    chain.forward(home_[a], home_pose[a]);
  }
  const double clearance = config_.random.clearance;
  const double home_gap = spheres.evaluate(home_pose[0], home_pose[1]).gap;
  char numbers[320];
  if (home_gap < clearance) {
    std::snprintf(numbers, sizeof numbers, "the arms' spheres are %.1f mm apart at home, below the %.1f mm",
                  1000 * home_gap, 1000 * clearance);
    throw Error(ErrorKind::Usage, "random scenario", std::to_string(seed) + "#" + std::to_string(index),
                std::string(numbers) + " every scenario needs (simulation.random.clearance): move the home pose "
                "(simulation.home) or lower the clearance");
  }
  long long too_far = 0, target_close = 0, target_body = 0, path_body = 0;
  for (int attempt = 0; attempt < kMaxDraws; ++attempt) {
    std::array<Eigen::VectorXd, 2> q;
    for (int a = 0; a < 2; ++a) {
      const kin::Chain& chain = model_->arms[static_cast<size_t>(a)].chain;
      q[a] = drawAround(chain, home_[a], config_.random.spread, rng);
      chain.forward(q[a], target_pose[a]);
    }
    const double path_distance =
        std::sqrt(runtime::segmentSegmentDistance2(home_pose[0].tip.translation(), target_pose[0].tip.translation(),
                                                   home_pose[1].tip.translation(), target_pose[1].tip.translation()));
    if (path_distance > config_.random.conflict_distance) {
      ++too_far;
      continue;
    }
    if (spheres.evaluate(target_pose[0], target_pose[1]).gap < clearance) {
      ++target_close;
      continue;
    }
    // A target inside the body's spheres is one no body-aware controller may reach.
    if (std::min(spheres.bodyGap(0, target_pose[0]), spheres.bodyGap(1, target_pose[1])) < clearance) {
      ++target_body;
      continue;
    }
    // So is a path through them: the nominal path of each arm alone must stay out of the
    // body's spheres (speed scaling keeps the path; only the other arm is to be waited for).
    if (!model_->body.empty() && (!driveAlone(0, target_pose[0].tip.translation(), &spheres) ||
                                  !driveAlone(1, target_pose[1].tip.translation(), &spheres))) {
      ++path_body;
      continue;
    }
    Scenario s = withTargets("random:" + std::to_string(seed) + "#" + std::to_string(index),
                             target_pose[0].tip.translation(), target_pose[1].tip.translation());
    if (config_.hold_orientation) {
      s.goals[0].orientation = target_pose[0].tip.linear();
      s.goals[1].orientation = target_pose[1].tip.linear();
    }
    return s;
  }
  std::snprintf(numbers, sizeof numbers,
                "%lld had tool paths farther apart than %.0f mm, %lld had targets whose spheres are closer than %.0f mm, "
                "%lld targets that near the body, %lld paths through it (or not reaching the target)",
                too_far, 1000 * config_.random.conflict_distance, target_close, 1000 * clearance, target_body, path_body);
  throw Error(ErrorKind::Usage, "random scenario", std::to_string(seed) + "#" + std::to_string(index),
              "no conflicting, collision-free target pair in " + std::to_string(kMaxDraws) + " draws: " + numbers +
                  " (raise simulation.random.conflict_distance or spread, lower its clearance, or move simulation.home "
                  "so the arms' workspaces overlap)");
}

std::vector<Scenario> ScenarioSet::standardSet() const {
  if (one_arm_) return {sweep(), towardBody()};
  std::vector<Scenario> out{sameTarget()};
  for (int v = 1; v <= crossingVariants(); ++v) out.push_back(crossing(v));
  return out;
}

std::vector<Scenario> ScenarioSet::standardAndRandom(uint64_t seed, int count) const {
  std::vector<Scenario> scenarios = standardSet();
  for (auto& s : randomBatch(seed, count)) scenarios.push_back(std::move(s));
  return scenarios;
}

std::vector<Scenario> ScenarioSet::randomBatch(uint64_t seed, int count) const {
  std::vector<Scenario> out;
  out.reserve(static_cast<size_t>(std::max(0, count)));
  for (int i = 0; i < count; ++i) out.push_back(random(seed, i));
  return out;
}

Scenario ScenarioSet::parse(const std::string& spec) const {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  auto integer = [&](const std::string& text, long long fallback) -> long long {
    if (text.empty() && fallback >= 0) return fallback;
    try {
      size_t used = 0;
      const long long value = std::stoll(text, &used);
      if (used == text.size() && value >= 0) return value;
    } catch (const std::exception&) {
    }
    throw Error(ErrorKind::Usage, "--scenario", spec, "'" + text + "' is not a non-negative integer");
  };
  if (kind == "same_target" && arg.empty()) return sameTarget();
  if (kind == "sweep" && arg.empty()) return sweep();
  if (kind == "toward_body" && arg.empty()) return towardBody();
  if (kind == "crossing") return crossing(static_cast<int>(integer(arg, 1)));
  if (kind == "random") {
    // random:SEED#INDEX is the INDEX-th scenario of the batch seeded SEED: the name validate
    // and tune print for each run, so any run of a batch can be replayed on its own.
    const auto hash = arg.find('#');
    if (hash == std::string::npos) return random(static_cast<uint64_t>(integer(arg, 1)), 0);
    const long long seed = integer(arg.substr(0, hash), -1);
    const long long index = integer(arg.substr(hash + 1), -1);
    if (index > 1000000) throw Error(ErrorKind::Usage, "--scenario", spec, "batch index above 1000000");
    return random(static_cast<uint64_t>(seed), static_cast<int>(index));
  }
  throw Error(ErrorKind::Usage, "--scenario", spec,
              one_arm_ ? "expected sweep, toward_body, random[:SEED] or random:SEED#INDEX (a one-arm robot)"
                       : "expected same_target, crossing[:1-3], random[:SEED] or random:SEED#INDEX");
}

}  // namespace sg::sim
