#pragma once
// `validate`: the standard scenarios (same_target, crossing 1-3) and a seeded random batch,
// run for every controller on a pool of threads, judged against the real meshes, and
// summarised per controller. Results do not depend on the thread count.
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "sphereguard/sim/metrics.h"
#include "sphereguard/sim/sequential_check.h"
#include "sphereguard/sim/simulator.h"

namespace sg::sim {

struct ValidationOptions {
  int batch = 200;                 // random scenarios
  uint64_t seed = 1;
  int threads = 2;
  std::vector<ControllerKind> controllers{kAllControllers.begin(), kAllControllers.end()};
  SimulationOptions simulation;
  ApfParameters apf;
  // Also run each scenario's sequential check (sequential_check.h): which scenarios a
  // speed-only controller can solve at all. Four runs of controller none per scenario.
  bool sequential_check = false;
  // Called from the worker threads (serialised) with a progress line, e.g. every 10%.
  std::function<void(const std::string&)> progress;
};

struct ControllerSummary {
  std::string controller;
  int runs = 0;
  int collisions = 0;              // runs in which the meshes touched at least once
  int collision_ticks = 0;
  double success_rate = 0;         // fraction of runs: both arms reached, no collision
  double reached_rate = 0;         // fraction of runs: both arms reached (collisions or not)
  double min_distance = 0;         // [m] smallest true distance over all runs
  double mean_time_to_target = 0;  // [s] over runs where both arms reached (NaN if none)
  int oscillations = 0;            // summed over runs and arms
  int stalls = 0;
  double min_beta = 0;
  double mean_path_length = 0;     // [m] per arm
  double mean_rms_jerk = 0;        // [m/s³] per arm
  // Smoothness, over runs (nearest-rank percentiles): direction reversals (runReversals, the
  // most of either arm) and rms jerk (runJerk, the worse arm).
  double reversals_median = 0, reversals_p95 = 0;
  int reversals_max = 0;
  double jerk_median = 0, jerk_p95 = 0;  // [m/s³]
  // The largest commanded joint acceleration as a fraction of its limit (NaN without limits),
  // and the ticks of all runs with a joint above its limit.
  double max_acceleration_ratio = std::numeric_limits<double>::quiet_NaN();
  int acceleration_violations = 0;
  // With the sequential check: the runs on scenarios that have a sequential order, and the
  // fraction of them that succeeded (NaN without the check or without such scenarios).
  int sequential_runs = 0;
  double sequential_success_rate = std::numeric_limits<double>::quiet_NaN();
};

struct ValidationResult {
  std::vector<RunMetrics> runs;                          // scenario-major, controllers in option order
  std::vector<ControllerSummary> summaries;              // in option order
  std::vector<std::string> scenarios;
  std::vector<SequentialOrder> sequential;               // per scenario; empty without the check
  bool one_arm = false;                                  // a one-arm robot (its second arm the placeholder)
  double wall_seconds = 0;
  const ControllerSummary* find(ControllerKind kind) const;
};

ValidationResult runValidation(const config::ControlModel& model, const MeshGroundTruth* truth,
                               const std::vector<Scenario>& scenarios, const ValidationOptions& options);

ControllerSummary summarize(const std::string& controller, const std::vector<const RunMetrics*>& runs);

// Nearest-rank percentile (fraction in (0, 1]) of `values`; 0 for none.
double percentile(std::vector<double> values, double fraction);

// The comparison table, controllers as rows (with the sequential check: a column of the
// success rate on the sequentially solvable scenarios, and a line saying how many there are).
std::string comparisonTable(const ValidationResult& result);
// Per controller: reversals (median, p95, max), rms jerk (median, p95) and the largest joint
// acceleration against its limit.
std::string smoothnessTable(const ValidationResult& result);
// {"controllers": {"none": {...}, ...}, "scenarios": N, "runs": [...]} (NaN/inf as null).
std::string validationJson(const ValidationResult& result, bool include_runs = true);

}  // namespace sg::sim
