#pragma once
// `sphereguard tune`: chooses the repulsion threshold ρ, the sigmoid's α and V_max and the
// per-link margins by derivative-free optimization (NLopt, inside the .cpp) over a batch of
// simulated conflicting scenarios judged on the real meshes. Objective: the mean time each
// arm needs to reach its target, an arm that never reaches counting as the whole run plus
// the time its remaining distance would take (so reaching more targets and reaching them
// sooner both lower it). Constraint: no mesh collision and a minimum true clearance over the
// whole batch (the config's search clearance). The search: the config's own setting, then a
// seeded Latin-hypercube screening of the bounds, then a local NLopt search from the best
// point so far (a local search from the defaults alone stays in their basin:
// docs/fit_experiments.md).
// The best feasible setting seen is kept, so the result is never worse on the training
// batch than the starting point when that was feasible.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "sphereguard/config/control_document.h"
#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/simulator.h"
#include "sphereguard/sim/tuning_config.h"

namespace sg::sim {

class MeshGroundTruth;

// Spheres whose margins share one scale: the k-th sphere-carrying link of every arm (so
// mirror-image arms keep mirror-image margins). Body spheres follow ρ only.
struct MarginGroup {
  std::string name;                // "link 3 (left_link3, right_link3)"
  std::vector<std::string> links;
};
std::vector<MarginGroup> marginGroups(const config::ControlModel& model);

struct TuningParameters {
  double rho = 0.05;                  // [m]
  double alpha = 6.0;
  double v_max = 0.25;                // [m/s]
  std::vector<double> margin_scale;   // one per margin group
};

// The model's own values (every margin scale 1).
TuningParameters currentParameters(const config::ControlModel& model, size_t group_count);

// `base` with the parameters applied: controller ρ, α, V_max; each arm sphere's margin
// m = m⁰ · (ρ/ρ⁰) · s_group, each body sphere's m = m⁰ · ρ/ρ⁰ (m⁰, ρ⁰: base's values).
config::ControlModel applyParameters(const config::ControlModel& base, const std::vector<MarginGroup>& groups,
                                     const TuningParameters& parameters);
// The same for a whole document: its metadata (sources, metrics) is kept, so that the tuned
// model can be written as the file it came from.
config::ControlDocument applyParameters(const config::ControlDocument& base, const std::vector<MarginGroup>& groups,
                                        const TuningParameters& parameters);

// A batch's results as the tuner sees them.
struct BatchScore {
  int runs = 0;
  int collisions = 0;                 // runs in which the meshes touched
  int arms_reached = 0;
  int arms_total = 0;
  double min_distance = std::numeric_limits<double>::infinity();  // [m] over the batch
  double mean_time_to_target = std::numeric_limits<double>::quiet_NaN();  // [s] over arms that reached
  double cost = 0;                    // [s] the objective (see the top of this file)
  bool feasible = false;              // no collision and min_distance >= clearance
};
BatchScore scoreBatch(const std::vector<RunMetrics>& runs, double clearance, double duration, double max_speed);

struct TuningEvaluation {
  int index = 0;                      // 1-based
  TuningParameters parameters;
  BatchScore score;
  bool best_so_far = false;
  bool screening = false;             // a point of the screening design (else: the start or the local search)
};

struct TuningOptions {
  TuningConfig config;
  SimulationOptions simulation;
  int threads = 2;
  uint64_t seed = 1;                  // of the screening design
  // Called after every evaluation (from the calling thread).
  std::function<void(const TuningEvaluation&)> progress;
};

struct TuningResult {
  std::vector<MarginGroup> groups;
  TuningParameters initial, best;
  BatchScore initial_score, best_score;
  std::vector<TuningEvaluation> evaluations;
  std::string algorithm;              // "NLopt LN_COBYLA"
  int screening = 0;                  // evaluations spent on the screening design
  std::string stop_reason;
  double wall_seconds = 0;
};

// Runs the model's own controller mode (paper or guarded) on every scenario.
BatchScore evaluateBatch(const config::ControlModel& model, const MeshGroundTruth* truth,
                         const std::vector<Scenario>& scenarios, const TuningOptions& options);

TuningResult tune(const config::ControlModel& base, const MeshGroundTruth* truth, const std::vector<Scenario>& training,
                  const TuningOptions& options);

// `count` points of a Latin hypercube in [0, 1]^dimension: every coordinate takes each of
// `count` equal strata once, in a seeded random order, at a seeded random place within the
// stratum. The same points on every platform for a seed.
std::vector<std::vector<double>> latinHypercube(size_t dimension, int count, uint64_t seed);

// "rho 50.0 mm, alpha 6.00, v_max 0.250 m/s, margins ×[1.00 1.00 ...]"
std::string formatParameters(const TuningParameters& parameters);
// "reached 57/60 arms, mean time 5.21 s, min distance 23.4 mm, 0 collisions"
std::string formatScore(const BatchScore& score);

}  // namespace sg::sim
