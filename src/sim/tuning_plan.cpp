#include "sphereguard/sim/tuning_plan.h"

#include <cstdio>
#include <sstream>

#include "sphereguard/common/error.h"

namespace sg::sim {

TuningPlan planTuning(const SimSetup& setup, const ScenarioSet& scenarios, TuningConfig config, uint64_t seed,
                      std::optional<uint64_t> holdout_seed, int threads, double duration) {
  TuningPlan plan;
  const config::ControllerParameters& controller = setup.model.controller;
  plan.guard_keeps_clearance =
      controller.mode == config::ControllerMode::Guarded && controller.guard_clearance >= config.clearance;
  if (plan.guard_keeps_clearance && !config.training_clearance) config.training_clearance = config.clearance;
  plan.tuning.config = config;
  plan.tuning.threads = threads;
  plan.tuning.seed = seed;
  plan.tuning.simulation = simulationOptionsFor(setup.simulation, duration);

  plan.holdout_seed = holdout_seed.value_or(seed + 1000003);
  if (plan.holdout_seed == seed)
    throw Error(ErrorKind::Usage, "--holdout-seed", std::to_string(plan.holdout_seed), "must differ from --seed");
  plan.training = scenarios.standardAndRandom(seed, config.batch);
  plan.holdout = scenarios.randomBatch(plan.holdout_seed, config.holdout_batch);
  return plan;
}

std::string describeTuningPlan(const TuningPlan& plan, const config::ControlModel& model) {
  const TuningConfig& config = plan.tuning.config;
  std::ostringstream out;
  const size_t standard = plan.training.size() - static_cast<size_t>(config.batch);
  out << "tune: " << plan.training.size() << " training scenarios (" << standard << " standard + "
      << config.batch << " random, seed " << plan.tuning.seed << "), " << plan.holdout.size() << " held-out (seed "
      << plan.holdout_seed << "); controller " << config::controllerModeName(model.controller.mode) << ", "
      << config.evaluations << " evaluations (the config's setting, " << config.screeningCount()
      << " screening points, then a local " << tuningAlgorithmName(config.algorithm)
      << " search) over rho, alpha, v_max and " << marginGroups(model).size()
      << " margin scales; required: no contact, clearance >= " << config.clearance * 1000 << " mm (the search demands "
      << config.searchClearance() * 1000 << " mm on its batch";
  if (plan.guard_keeps_clearance)
    out << ": the guard keeps sphere gaps >= " << model.controller.guard_clearance * 1000 << " mm";
  out << ")";
  return out.str();
}

std::string formatEvaluation(const TuningEvaluation& evaluation, int budget) {
  char head[48];
  std::snprintf(head, sizeof head, "  eval %3d/%d %-7s ", evaluation.index, budget,
                evaluation.index == 1 ? "start" : evaluation.screening ? "screen" : "local");
  return head + formatParameters(evaluation.parameters) + "\n      -> " + formatScore(evaluation.score) +
         (evaluation.score.feasible ? "" : "  [infeasible]") + (evaluation.best_so_far ? "  [best]" : "");
}

}  // namespace sg::sim
