#pragma once
// What `tune` runs, decided before the search: the tuning options (the config's section with
// the flags applied, the simulation options, the clearance the search demands) and the
// training and held-out batches, drawn once from the untuned model (scenarios depend on the
// radii, which tuning does not change), so that every evaluation sees the same runs.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/sim_setup.h"
#include "sphereguard/sim/tuner.h"

namespace sg::sim {

struct TuningPlan {
  TuningOptions tuning;
  std::vector<Scenario> training;  // the standard scenarios, then `config.batch` random ones
  std::vector<Scenario> holdout;   // `config.holdout_batch` random ones of another seed
  uint64_t holdout_seed = 0;       // (the training batch's seed is tuning.seed)
  // The model's guard keeps sphere gaps of at least the required clearance, which keeps the
  // true clearance on any batch (the spheres enclose the meshes): the search then demands just
  // the clearance on its batch, unless the config or flags say otherwise.
  bool guard_keeps_clearance = false;
};

// `holdout_seed`: unset, seed + 1000003. Throws sg::Error(Usage) when it equals `seed`.
TuningPlan planTuning(const SimSetup& setup, const ScenarioSet& scenarios, TuningConfig config, uint64_t seed,
                      std::optional<uint64_t> holdout_seed, int threads, double duration);

// One line: batches, controller, evaluations, search, the parameters and the requirement.
std::string describeTuningPlan(const TuningPlan& plan, const config::ControlModel& model);

// "  eval   3/60 screen  PARAMETERS\n      -> SCORE  [best]": the progress line of one evaluation.
std::string formatEvaluation(const TuningEvaluation& evaluation, int budget);

}  // namespace sg::sim
