#include "sphereguard/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "sphereguard/common/error.h"

namespace sg::sim {

void limitJointVelocity(const kin::Chain& chain, Eigen::VectorXd& qdot) {
  double worst = 1.0;
  for (int k = 0; k < chain.dof(); ++k) {
    const double limit = chain.joints()[static_cast<size_t>(k)].max_velocity;
    if (limit > 0) worst = std::max(worst, std::abs(qdot[k]) / limit);
  }
  if (!std::isfinite(worst)) {
    qdot.setZero();
    return;
  }
  if (worst > 1.0) qdot /= worst;
}

namespace {

struct DeferredDistance {
  double lower_bound;
  kin::ChainPose arm0, arm1;
};

// The exact distance of every tick that could hold the run's minimum or a contact: ticks in
// order of their lower bound, each computed with the smallest distance so far as cutoff,
// until the next bound reaches it (every later tick is then at least that far). A tick
// whose bound is 0 may touch and is always computed; a cutoff of at least 1 nm keeps
// contacts detectable once the minimum is 0.
void fillDistancesForMetrics(const MeshGroundTruth& truth, const std::vector<DeferredDistance>& ticks, Trace& trace) {
  std::vector<size_t> order(ticks.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return ticks[a].lower_bound < ticks[b].lower_bound; });
  constexpr double kContactCutoff = 1e-9;
  double smallest = std::numeric_limits<double>::infinity();
  for (size_t i : order) {
    const DeferredDistance& tick = ticks[i];
    if (tick.lower_bound > 0 && tick.lower_bound >= smallest) break;
    const double d = truth.minimumDistance(tick.arm0, tick.arm1, std::max(smallest, kContactCutoff)).distance;
    trace.samples[i].true_distance = d;
    smallest = std::min(smallest, d);
  }
}

}  // namespace

Simulator::Simulator(const config::ControlModel& model, const MeshGroundTruth* truth)
    : model_(&model), truth_(truth), spheres_(model), dt_(1.0 / model.controller.rate_hz) {
  if (model.arms.size() < 2) throw Error(ErrorKind::Arm, model.robot_name, "arms", "the simulation needs two arms");
  if (!(model.controller.rate_hz > 0))
    throw Error(ErrorKind::ControlYaml, model.robot_name, "controller.rate_hz", "must be > 0");
}

RunResult Simulator::run(const Scenario& scenario, SimController& controller, const SimulationOptions& options) const {
  RunResult result;
  Trace& trace = result.trace;
  trace.scenario = scenario.name;
  trace.controller = controllerKindName(controller.kind());
  trace.dt = dt_;
  std::array<NominalPlanner, 2> planners;
  std::array<ArmTickState, 2> arms;
  ControllerOutput out;
  for (int a = 0; a < 2; ++a) {
    const kin::Chain& chain = model_->arms[static_cast<size_t>(a)].chain;
    trace.arm_names[a] = model_->arms[static_cast<size_t>(a)].name;
    trace.max_acceleration[a].resize(chain.dof());
    for (int k = 0; k < chain.dof(); ++k) trace.max_acceleration[a][k] = kin::accelerationLimit(chain.joints()[static_cast<size_t>(k)]);
    trace.targets[a] = scenario.goals[a].waypoints.back();
    planners[a] = NominalPlanner(scenario.goals[a], options.planner);
    arms[a].q = clampToLimits(chain, scenario.home[a]);
    arms[a].pose.resize(chain.dof());
    arms[a].tip_jacobian.resize(6, chain.dof());
    out.qdot[a].setZero(chain.dof());
  }
  const int max_ticks = static_cast<int>(std::ceil(options.duration / dt_));
  const int settle_ticks = options.settle_time > 0 ? static_cast<int>(std::ceil(options.settle_time / dt_)) : -1;
  int settled_for = 0;
  trace.samples.reserve(static_cast<size_t>(max_ticks) + 1);
  std::vector<DeferredDistance> deferred;  // per tick, when the distances are computed after the run
  if (truth_ != nullptr && !options.trace_every_distance) deferred.reserve(static_cast<size_t>(max_ticks) + 1);
  for (int tick = 0; tick <= max_ticks; ++tick) {
    const bool last = tick == max_ticks;
    TraceSample sample;
    sample.t = tick * dt_;
    bool both_within = true;
    for (int a = 0; a < 2; ++a) {
      const kin::Chain& chain = model_->arms[static_cast<size_t>(a)].chain;
      chain.forward(arms[a].q, arms[a].pose);
      chain.tipJacobian(arms[a].pose, arms[a].tip_jacobian);
      arms[a].planned = planners[a].plan(arms[a].pose.tip);
      if (!planners[a].holdsOrientation())
        arms[a].planned = positionOnlyTwist(chain, arms[a].q, arms[a].tip_jacobian, arms[a].planned.head<3>(),
                                            model_->controller.damping);
      sample.q[a] = arms[a].q;
      sample.ee[a] = arms[a].pose.tip.translation();
      sample.target_error[a] = (planners[a].target() - sample.ee[a]).norm();
      arms[a].goal_distance = sample.target_error[a];
      sample.planned_speed[a] = arms[a].planned.head<3>().norm();
      both_within = both_within && sample.target_error[a] < options.metrics.tolerance;
    }
    const SphereGap gap = spheres_.evaluate(arms[0].pose, arms[1].pose);
    sample.sphere_gap = gap.gap;
    sample.beta_min = gap.beta_min;
    if (truth_ != nullptr) {
      if (options.trace_every_distance)
        sample.true_distance = truth_->minimumDistance(arms[0].pose, arms[1].pose).distance;
      else
        deferred.push_back({truth_->lowerBound(arms[0].pose, arms[1].pose), arms[0].pose, arms[1].pose});
    }
    settled_for = both_within ? settled_for + 1 : 0;
    const bool settled = settle_ticks > 0 && settled_for >= settle_ticks;
    if (last || settled) {
      // The final state: recorded, not commanded.
      for (int a = 0; a < 2; ++a) sample.qdot[a].setZero(arms[a].q.size());
      sample.final_state = true;
      trace.samples.push_back(std::move(sample));
      break;
    }
    for (int a = 0; a < 2; ++a) out.qdot[a].setZero();
    out.beta_min = out.repulsive_speed = out.gamma = kNotApplicable;
    out.scale = {kNotApplicable, kNotApplicable};
    out.status = runtime::Status::Ok;
    controller.step(arms, out);
    for (int a = 0; a < 2; ++a) {
      const kin::Chain& chain = model_->arms[static_cast<size_t>(a)].chain;
      Eigen::VectorXd& qdot = out.qdot[a];
      for (int k = 0; k < qdot.size(); ++k)
        if (!std::isfinite(qdot[k])) throw Error(ErrorKind::Internal, "simulation", scenario.name,
                                                 std::string(controllerKindName(controller.kind())) +
                                                     " commanded a non-finite joint velocity");
      limitJointVelocity(chain, qdot);
      sample.qdot[a] = qdot;
      sample.commanded_speed[a] = (arms[a].tip_jacobian.topRows<3>() * qdot).norm();
      sample.scale[a] = out.scale[a];
      arms[a].q = clampToLimits(chain, arms[a].q + qdot * dt_);
    }
    sample.repulsive_speed = out.repulsive_speed;
    sample.gamma = out.gamma;
    sample.status = out.status;
    trace.samples.push_back(std::move(sample));
  }
  if (!deferred.empty()) fillDistancesForMetrics(*truth_, deferred, trace);
  result.metrics = computeMetrics(trace, options.metrics);
  return result;
}

SimulationOptions simulationOptionsFor(const SimulationConfig& config, double duration) {
  SimulationOptions options;
  options.duration = duration > 0 ? duration : config.duration;
  options.planner = config.planner;
  options.metrics.tolerance = config.planner.tolerance;
  return options;
}

}  // namespace sg::sim
