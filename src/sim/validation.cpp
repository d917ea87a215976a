#include "sphereguard/sim/validation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "sphereguard/common/parallel_for.h"

namespace sg::sim {
namespace {

nlohmann::json finite(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

nlohmann::json summaryJson(const ControllerSummary& s) {
  return {{"runs", s.runs},
          {"collisions", s.collisions},
          {"collision_ticks", s.collision_ticks},
          {"success_rate", s.success_rate},
          {"reached_rate", s.reached_rate},
          {"min_distance", finite(s.min_distance)},
          {"mean_time_to_target", finite(s.mean_time_to_target)},
          {"oscillations", s.oscillations},
          {"stalls", s.stalls},
          {"min_beta", finite(s.min_beta)},
          {"mean_path_length", finite(s.mean_path_length)},
          {"mean_rms_jerk", finite(s.mean_rms_jerk)},
          {"reversals_median", s.reversals_median},
          {"reversals_p95", s.reversals_p95},
          {"reversals_max", s.reversals_max},
          {"rms_jerk_median", finite(s.jerk_median)},
          {"rms_jerk_p95", finite(s.jerk_p95)},
          {"max_acceleration_ratio", finite(s.max_acceleration_ratio)},
          {"acceleration_violations", s.acceleration_violations},
          {"sequential_runs", s.sequential_runs},
          {"sequential_success_rate", finite(s.sequential_success_rate)}};
}

}  // namespace

const ControllerSummary* ValidationResult::find(ControllerKind kind) const {
  for (const auto& s : summaries)
    if (s.controller == controllerKindName(kind)) return &s;
  return nullptr;
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<size_t>(std::ceil(fraction * static_cast<double>(values.size())));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

ControllerSummary summarize(const std::string& controller, const std::vector<const RunMetrics*>& runs) {
  ControllerSummary s;
  s.controller = controller;
  s.runs = static_cast<int>(runs.size());
  s.min_distance = std::numeric_limits<double>::infinity();
  s.min_beta = std::numeric_limits<double>::infinity();
  int successes = 0, reached = 0, timed = 0;
  double time_sum = 0, path_sum = 0, jerk_sum = 0;
  int arm_runs = 0;  // arms over all runs (a one-arm robot's placeholder not counted)
  std::vector<double> reversals, jerks;
  for (const RunMetrics* r : runs) {
    reversals.push_back(runReversals(*r));
    jerks.push_back(runJerk(*r));
    s.reversals_max = std::max(s.reversals_max, runReversals(*r));
    if (r->collision_ticks > 0) ++s.collisions;
    s.collision_ticks += r->collision_ticks;
    if (r->success) ++successes;
    if (r->arms[0].reached && r->arms[1].reached) ++reached;
    if (!std::isnan(r->time_to_target)) {
      time_sum += r->time_to_target;
      ++timed;
    }
    s.min_distance = std::min(s.min_distance, r->min_distance);
    s.min_beta = std::min(s.min_beta, r->min_beta);
    for (const auto& arm : r->arms) {
      if (arm.placeholder) continue;
      ++arm_runs;
      s.oscillations += arm.oscillations;
      s.stalls += arm.stalls;
      path_sum += arm.path_length;
      jerk_sum += arm.rms_jerk;
      if (!std::isnan(arm.max_acceleration_ratio))
        s.max_acceleration_ratio = std::isnan(s.max_acceleration_ratio)
                                       ? arm.max_acceleration_ratio
                                       : std::max(s.max_acceleration_ratio, arm.max_acceleration_ratio);
      s.acceleration_violations += arm.acceleration_violations;
    }
  }
  s.reversals_median = percentile(reversals, 0.5);
  s.reversals_p95 = percentile(reversals, 0.95);
  s.jerk_median = percentile(jerks, 0.5);
  s.jerk_p95 = percentile(jerks, 0.95);
  const double n = std::max<size_t>(1, runs.size());
  s.success_rate = successes / n;
  s.reached_rate = reached / n;
  s.mean_time_to_target = timed > 0 ? time_sum / timed : std::numeric_limits<double>::quiet_NaN();
  s.mean_path_length = path_sum / std::max(1, arm_runs);
  s.mean_rms_jerk = jerk_sum / std::max(1, arm_runs);
  return s;
}

ValidationResult runValidation(const config::ControlModel& model, const MeshGroundTruth* truth,
                               const std::vector<Scenario>& scenarios, const ValidationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ValidationResult result;
  for (const auto& s : scenarios) result.scenarios.push_back(s.name);
  result.one_arm = config::isPaddedOneArm(model);
  const size_t n_controllers = options.controllers.size();
  const size_t run_jobs = scenarios.size() * n_controllers;
  // The sequential checks are jobs of the same pool, after the runs.
  const size_t total = run_jobs + (options.sequential_check ? scenarios.size() : 0);
  result.runs.resize(run_jobs);
  if (options.sequential_check) result.sequential.assign(scenarios.size(), SequentialOrder::Neither);
  const Simulator simulator(model, truth);
  // Only the metrics are kept: the mesh distance is needed at the ticks that decide them.
  SimulationOptions simulation = options.simulation;
  simulation.trace_every_distance = false;
  std::atomic<size_t> done{0};
  std::mutex report_mutex;
  size_t reported_decile = 0;
  parallelFor(total, std::max(1, options.threads), [&](size_t job) {
    if (job >= run_jobs) {
      result.sequential[job - run_jobs] = sequentialOrder(simulator, model, scenarios[job - run_jobs], simulation);
    } else {
      const Scenario& scenario = scenarios[job / n_controllers];
      const ControllerKind kind = options.controllers[job % n_controllers];
      auto controller = makeController(kind, model, options.apf);
      result.runs[job] = simulator.run(scenario, *controller, simulation).metrics;
    }
    const size_t finished = done.fetch_add(1) + 1;
    if (options.progress) {
      std::lock_guard<std::mutex> lock(report_mutex);
      const size_t decile = finished * 10 / total;
      if (decile > reported_decile) {
        reported_decile = decile;
        char line[128];
        std::snprintf(line, sizeof line, "validate: %zu/%zu jobs (%zu%%), %.1f s", finished, total, decile * 10,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        options.progress(line);
      }
    }
  });
  for (size_t c = 0; c < n_controllers; ++c) {
    std::vector<const RunMetrics*> runs;
    std::vector<const RunMetrics*> sequential_runs;
    for (size_t s = 0; s < scenarios.size(); ++s) {
      runs.push_back(&result.runs[s * n_controllers + c]);
      if (!result.sequential.empty() && result.sequential[s] != SequentialOrder::Neither)
        sequential_runs.push_back(runs.back());
    }
    ControllerSummary summary = summarize(controllerKindName(options.controllers[c]), runs);
    if (!sequential_runs.empty()) {
      summary.sequential_runs = static_cast<int>(sequential_runs.size());
      summary.sequential_success_rate = summarize(summary.controller, sequential_runs).success_rate;
    }
    result.summaries.push_back(std::move(summary));
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string comparisonTable(const ValidationResult& result) {
  std::ostringstream out;
  const bool sequential = !result.sequential.empty();
  char line[256];
  std::snprintf(line, sizeof line, "%-9s %5s %10s %8s %13s %10s %12s %7s %8s%s\n", "controller", "runs", "collisions",
                "success", "min_dist[mm]", "mean_t[s]", "oscillations", "stalls", "min_beta",
                sequential ? "  success(seq)" : "");
  out << line;
  for (const auto& s : result.summaries) {
    std::snprintf(line, sizeof line, "%-10s %4d %10d %7.1f%% %13.1f %10.2f %12d %7d %8.3f", s.controller.c_str(), s.runs,
                  s.collisions, 100 * s.success_rate, 1000 * s.min_distance, s.mean_time_to_target, s.oscillations,
                  s.stalls, s.min_beta);
    out << line;
    if (sequential) {
      std::snprintf(line, sizeof line, " %13.1f%%", 100 * s.sequential_success_rate);
      out << line;
    }
    out << "\n";
  }
  if (sequential) {
    const auto count = [&](SequentialOrder o) { return std::count(result.sequential.begin(), result.sequential.end(), o); };
    const auto solvable = result.sequential.size() - static_cast<size_t>(count(SequentialOrder::Neither));
    if (result.one_arm) {
      std::snprintf(line, sizeof line,
                    "solvable: %zu of %zu scenarios (the arm, with no avoidance, gets there without touching its body "
                    "or itself:\nsuccess(seq) is on the %zu)\n",
                    solvable, result.sequential.size(), solvable);
      out << line;
      return out.str();
    }
    std::snprintf(line, sizeof line,
                  "sequentially solvable: %zu of %zu scenarios (%ld left first, %ld right first; the others have no "
                  "order in which\none arm, then the other, gets there without contact: success(seq) is on the %zu)\n",
                  solvable, result.sequential.size(), static_cast<long>(count(SequentialOrder::LeftFirst)),
                  static_cast<long>(count(SequentialOrder::RightFirst)), solvable);
    out << line;
  }
  return out.str();
}

std::string smoothnessTable(const ValidationResult& result) {
  std::ostringstream out;
  char line[256];
  out << "smoothness per run (reversals: sign changes of an arm's progress toward its target, the most of\n"
         "either arm; rms jerk of the worse arm's tool; acceleration: the largest commanded joint acceleration\n"
         "as a fraction of its limit, and the ticks above a limit):\n";
  std::snprintf(line, sizeof line, "%-10s %14s %14s %8s %14s %14s %11s %11s\n", "controller", "reversals p50",
                "reversals p95", "max", "jerk p50", "jerk p95", "accel/limit", "ticks over");
  out << line;
  for (const auto& s : result.summaries) {
    std::snprintf(line, sizeof line, "%-10s %14.0f %14.0f %8d %10.1f m/s3 %10.1f m/s3 %11.2f %11d\n", s.controller.c_str(),
                  s.reversals_median, s.reversals_p95, s.reversals_max, s.jerk_median, s.jerk_p95,
                  s.max_acceleration_ratio, s.acceleration_violations);
    out << line;
  }
  return out.str();
}

std::string validationJson(const ValidationResult& result, bool include_runs) {
  nlohmann::json root;
  root["controllers"] = nlohmann::json::object();
  for (const auto& s : result.summaries) root["controllers"][s.controller] = summaryJson(s);
  root["scenarios"] = result.scenarios;
  if (!result.sequential.empty()) {
    nlohmann::json orders = nlohmann::json::array();
    for (const SequentialOrder o : result.sequential) orders.push_back(sequentialOrderName(o));
    root["sequential_order"] = orders;  // per scenario, in the order of "scenarios"
  }
  root["wall_seconds"] = result.wall_seconds;
  if (include_runs) {
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& r : result.runs) {
      nlohmann::json arms = nlohmann::json::array();
      for (const auto& a : r.arms)
        arms.push_back({{"reached", a.reached},
                        {"final_error", finite(a.final_error)},
                        {"time_to_target", finite(a.time_to_target)},
                        {"path_length", finite(a.path_length)},
                        {"oscillations", a.oscillations},
                        {"stalls", a.stalls},
                        {"rms_jerk", finite(a.rms_jerk)},
                        {"max_acceleration", finite(a.max_acceleration)},
                        {"max_acceleration_ratio", finite(a.max_acceleration_ratio)},
                        {"acceleration_violations", a.acceleration_violations}});
      runs.push_back({{"scenario", r.scenario},
                      {"controller", r.controller},
                      {"duration", r.duration},
                      {"collision_ticks", r.collision_ticks},
                      {"collision_events", r.collision_events},
                      {"min_distance", finite(r.min_distance)},
                      {"min_sphere_gap", finite(r.min_sphere_gap)},
                      {"min_beta", finite(r.min_beta)},
                      {"success", r.success},
                      {"arms", arms}});
    }
    root["runs"] = runs;
  }
  return root.dump(2) + "\n";
}

}  // namespace sg::sim
