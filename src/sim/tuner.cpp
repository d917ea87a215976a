#include "sphereguard/sim/tuner.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <numeric>
#include <random>

#include "sphereguard/common/error.h"
#include "sphereguard/sim/validation.h"

namespace sg::sim {
namespace {

ControllerKind controllerOf(const config::ControlModel& model) {
  return model.controller.mode == config::ControllerMode::Paper ? ControllerKind::Paper : ControllerKind::Guarded;
}

// The optimizer works on u ∈ [0, 1]^d, each coordinate one parameter's position within its
// bounds: the parameters differ by two orders of magnitude (ρ in metres, α around 6), and a
// unit cube gives every one the same initial step.
struct Coordinates {
  std::vector<Interval> bounds;  // rho, alpha, v_max, then one per margin group

  size_t size() const { return bounds.size(); }

  std::vector<double> toUnit(const TuningParameters& p) const {
    std::vector<double> values{p.rho, p.alpha, p.v_max};
    values.insert(values.end(), p.margin_scale.begin(), p.margin_scale.end());
    std::vector<double> u(values.size());
    for (size_t i = 0; i < values.size(); ++i) {
      const double span = bounds[i].hi - bounds[i].lo;
      u[i] = span > 0 ? std::clamp((values[i] - bounds[i].lo) / span, 0.0, 1.0) : 0.0;
    }
    return u;
  }

  TuningParameters fromUnit(const double* u) const {
    auto at = [&](size_t i) { return bounds[i].lo + std::clamp(u[i], 0.0, 1.0) * (bounds[i].hi - bounds[i].lo); };
    TuningParameters p;
    p.rho = at(0);
    p.alpha = at(1);
    p.v_max = at(2);
    for (size_t i = 3; i < bounds.size(); ++i) p.margin_scale.push_back(at(i));
    return p;
  }
};

// What NLopt's callbacks share. COBYLA asks for the objective and then the constraint at
// the same point; the batch is simulated once per point.
struct Search {
  const config::ControlModel* base = nullptr;
  const MeshGroundTruth* truth = nullptr;
  const std::vector<Scenario>* training = nullptr;
  const TuningOptions* options = nullptr;
  Coordinates coordinates;
  TuningResult* result = nullptr;
  bool penalized = false;                   // objective carries the constraint (sbplx, neldermead)
  bool screening = false;                   // the points being evaluated are the screening design's
  // Every point evaluated: the simulation is deterministic, so a point NLopt asks for again
  // (its start, the screening's best) costs no second batch.
  std::map<std::vector<double>, BatchScore> seen;
  std::vector<double> best_u;
  double best_cost = std::numeric_limits<double>::infinity();
  double best_violation = std::numeric_limits<double>::infinity();
  std::exception_ptr failure;
  nlopt_opt opt = nullptr;

  // Clearance shortfall in units of the required clearance (≤ 0: satisfied); a collision
  // counts as the whole clearance missing plus one per colliding run.
  double violation(const BatchScore& s) const {
    const double clearance = std::max(options->config.clearance, 1e-3);
    const double shortfall = std::isfinite(s.min_distance) ? (options->config.clearance - s.min_distance) / clearance : -1.0;
    return s.collisions > 0 ? std::max(shortfall, 1.0) + s.collisions : shortfall;
  }

  const BatchScore& at(const double* u) {
    std::vector<double> key(u, u + coordinates.size());
    if (auto it = seen.find(key); it != seen.end()) return it->second;
    TuningEvaluation evaluation;
    evaluation.index = static_cast<int>(result->evaluations.size()) + 1;
    evaluation.screening = screening;
    evaluation.parameters = coordinates.fromUnit(u);
    const config::ControlModel model = applyParameters(*base, result->groups, evaluation.parameters);
    evaluation.score = evaluateBatch(model, truth, *training, *options);
    const BatchScore& score = seen.emplace(key, evaluation.score).first->second;
    // Best: feasible with the lowest cost; while nothing is feasible, the least violation.
    const double v = violation(score);
    const bool better = score.feasible ? (best_violation > 0 || score.cost < best_cost)
                                       : (best_violation > 0 && v < best_violation);
    if (better) {
      best_cost = score.cost;
      best_violation = score.feasible ? 0.0 : v;
      best_u = std::move(key);
      result->best = evaluation.parameters;
      result->best_score = score;
      evaluation.best_so_far = true;
    }
    if (evaluation.index == 1) {
      result->initial = evaluation.parameters;
      result->initial_score = score;
    }
    result->evaluations.push_back(evaluation);
    if (options->progress) options->progress(evaluation);
    return score;
  }
};

// NLopt's C API cannot carry an exception through its callbacks: the first failure is kept,
// the search is stopped, and tune() rethrows it.
double failed(Search& search) {
  if (!search.failure) search.failure = std::current_exception();
  nlopt_force_stop(search.opt);
  return HUGE_VAL;
}

double objective(unsigned, const double* u, double*, void* data) {  // derivative-free: no gradient
  auto& search = *static_cast<Search*>(data);
  try {
    const BatchScore& s = search.at(u);
    if (!search.penalized) return s.cost;
    // Penalty: a violated constraint costs more than any feasible setting can (cost is at
    // most about the run duration plus the slowest arm's remaining travel).
    const double v = search.violation(s);
    return v > 0 ? s.cost + 10.0 * search.options->simulation.duration * (1.0 + v) : s.cost;
  } catch (...) {
    return failed(search);
  }
}

double clearanceConstraint(unsigned, const double* u, double*, void* data) {
  auto& search = *static_cast<Search*>(data);
  try {
    return search.violation(search.at(u));
  } catch (...) {
    return failed(search);
  }
}

const char* stopReason(nlopt_result code) {
  switch (code) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stop value reached";
    case NLOPT_FTOL_REACHED: return "objective converged (ftol)";
    case NLOPT_XTOL_REACHED: return "parameters converged (xtol)";
    case NLOPT_MAXEVAL_REACHED: return "evaluation budget spent";
    case NLOPT_MAXTIME_REACHED: return "time limit";
    case NLOPT_ROUNDOFF_LIMITED: return "round-off limited";
    case NLOPT_FORCED_STOP: return "forced stop";
    default: return "failure";
  }
}

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace

std::vector<MarginGroup> marginGroups(const config::ControlModel& model) {
  // Position k of a link = the k-th distinct sphere link of its arm, in sphere order.
  std::vector<MarginGroup> groups;
  for (const auto& arm : model.arms) {
    std::vector<std::string> links;
    for (const auto& s : arm.spheres)
      if (std::find(links.begin(), links.end(), s.link) == links.end()) links.push_back(s.link);
    for (size_t k = 0; k < links.size(); ++k) {
      if (groups.size() <= k) groups.push_back({"", {}});
      groups[k].links.push_back(links[k]);
    }
  }
  for (size_t k = 0; k < groups.size(); ++k) {
    std::string list;
    for (const auto& l : groups[k].links) list += (list.empty() ? "" : ", ") + l;
    groups[k].name = "link " + std::to_string(k + 1) + " (" + list + ")";
  }
  return groups;
}

TuningParameters currentParameters(const config::ControlModel& model, size_t group_count) {
  TuningParameters p;
  p.rho = model.controller.rho;
  p.alpha = model.controller.alpha;
  p.v_max = model.controller.v_max;
  p.margin_scale.assign(group_count, 1.0);
  return p;
}

config::ControlModel applyParameters(const config::ControlModel& base, const std::vector<MarginGroup>& groups,
                                     const TuningParameters& parameters) {
  if (parameters.margin_scale.size() != groups.size())
    throw Error(ErrorKind::Internal, "applyParameters", "margin_scale",
                std::to_string(parameters.margin_scale.size()) + " scales for " + std::to_string(groups.size()) +
                    " margin groups");
  std::map<std::string, double> scale_of_link;
  for (size_t g = 0; g < groups.size(); ++g)
    for (const auto& link : groups[g].links) scale_of_link[link] = parameters.margin_scale[g];
  const double rho_ratio = base.controller.rho > 0 ? parameters.rho / base.controller.rho : 1.0;
  config::ControlModel model = base;
  model.controller.rho = parameters.rho;
  model.controller.alpha = parameters.alpha;
  model.controller.v_max = parameters.v_max;
  for (auto& arm : model.arms)
    for (auto& s : arm.spheres) {
      auto it = scale_of_link.find(s.link);
      s.margin *= rho_ratio * (it == scale_of_link.end() ? 1.0 : it->second);
    }
  for (auto& b : model.body) b.margin *= rho_ratio;
  return model;
}

config::ControlDocument applyParameters(const config::ControlDocument& base, const std::vector<MarginGroup>& groups,
                                        const TuningParameters& parameters) {
  config::ControlDocument tuned = base;
  static_cast<config::ControlModel&>(tuned) = applyParameters(static_cast<const config::ControlModel&>(base), groups, parameters);
  return tuned;
}

BatchScore scoreBatch(const std::vector<RunMetrics>& runs, double clearance, double duration, double max_speed) {
  BatchScore s;
  s.runs = static_cast<int>(runs.size());
  double time_sum = 0, cost_sum = 0;
  for (const auto& r : runs) {
    if (r.collision_ticks > 0) ++s.collisions;
    s.min_distance = std::min(s.min_distance, r.min_distance);
    for (const auto& arm : r.arms) {
      if (arm.placeholder) continue;
      ++s.arms_total;
      if (arm.reached && std::isfinite(arm.time_to_target)) {
        ++s.arms_reached;
        time_sum += arm.time_to_target;
        cost_sum += arm.time_to_target;
      } else {
        // Not reached: the whole run, plus the time the remaining distance would take at
        // the planner's speed cap, so getting closer still counts.
        cost_sum += duration + arm.final_error / std::max(max_speed, 1e-6);
      }
    }
  }
  if (s.arms_reached > 0) s.mean_time_to_target = time_sum / s.arms_reached;
  s.cost = s.arms_total > 0 ? cost_sum / s.arms_total : 0.0;
  s.feasible = s.collisions == 0 && !(s.min_distance < clearance);
  return s;
}

BatchScore evaluateBatch(const config::ControlModel& model, const MeshGroundTruth* truth,
                         const std::vector<Scenario>& scenarios, const TuningOptions& options) {
  ValidationOptions v;
  v.controllers = {controllerOf(model)};
  v.threads = options.threads;
  v.simulation = options.simulation;
  const ValidationResult result = runValidation(model, truth, scenarios, v);
  return scoreBatch(result.runs, options.config.clearance, options.simulation.duration,
                    options.simulation.planner.max_speed);
}

TuningResult tune(const config::ControlModel& base, const MeshGroundTruth* truth, const std::vector<Scenario>& training,
                  const TuningOptions& options) {
  if (training.empty()) throw Error(ErrorKind::Usage, "tune", "--batch", "the training batch is empty");
  // The search demands the (larger) search clearance on its own batch, so that the tuned
  // setting keeps the required one on batches it never saw.
  TuningOptions search_options = options;
  search_options.config.clearance = options.config.searchClearance();
  const auto start_time = std::chrono::steady_clock::now();
  TuningResult result;
  result.groups = marginGroups(base);

  const TuningBounds& b = options.config.bounds;
  Search search;
  search.base = &base;
  search.truth = truth;
  search.training = &training;
  search.options = &search_options;
  search.result = &result;
  search.coordinates.bounds = {b.rho, b.alpha, b.v_max};
  search.coordinates.bounds.insert(search.coordinates.bounds.end(), result.groups.size(), b.margin_scale);
  const size_t n = search.coordinates.size();

  nlopt_algorithm algorithm = NLOPT_LN_COBYLA;
  switch (options.config.algorithm) {
    case TuningAlgorithm::Cobyla: algorithm = NLOPT_LN_COBYLA; break;
    case TuningAlgorithm::Sbplx: algorithm = NLOPT_LN_SBPLX; break;
    case TuningAlgorithm::NelderMead: algorithm = NLOPT_LN_NELDERMEAD; break;
  }
  search.penalized = algorithm != NLOPT_LN_COBYLA;
  result.algorithm = std::string("NLopt ") +
                     (algorithm == NLOPT_LN_COBYLA ? "LN_COBYLA" : algorithm == NLOPT_LN_SBPLX ? "LN_SBPLX" : "LN_NELDERMEAD");

  // 1. The model's own setting (clamped into the bounds), 2. the screening design, then
  // 3. the local search from the best of those, on what is left of the budget.
  const int budget = std::max(1, options.config.evaluations);
  const std::vector<double> start = search.coordinates.toUnit(currentParameters(base, result.groups.size()));
  search.at(start.data());
  search.screening = true;
  for (const auto& point : latinHypercube(n, options.config.screeningCount(), options.seed)) {
    if (static_cast<int>(result.evaluations.size()) >= budget) break;
    search.at(point.data());
  }
  search.screening = false;
  result.screening = static_cast<int>(result.evaluations.size()) - 1;
  std::vector<double> u = search.best_u.empty() ? start : search.best_u;
  const int local_budget = budget - static_cast<int>(result.evaluations.size());
  if (local_budget <= 0) {
    result.stop_reason = "evaluation budget spent";
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    return result;
  }

  nlopt_opt opt = nlopt_create(algorithm, static_cast<unsigned>(n));
  search.opt = opt;
  const std::vector<double> lower(n, 0.0), upper(n, 1.0);
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_min_objective(opt, objective, &search);
  if (!search.penalized) nlopt_add_inequality_constraint(opt, clearanceConstraint, &search, 1e-6);
  nlopt_set_maxeval(opt, local_budget + 1);  // + its start, evaluated already (no second batch)
  nlopt_set_xtol_abs1(opt, 1e-3);  // a thousandth of each range: finer changes do not show in a batch
  const std::vector<double> step(n, 0.2);
  nlopt_set_initial_step(opt, step.data());

  double value = 0;
  const nlopt_result code = nlopt_optimize(opt, u.data(), &value);
  nlopt_destroy(opt);
  if (search.failure) std::rethrow_exception(search.failure);
  if (result.evaluations.empty())
    throw Error(ErrorKind::Internal, "tune", "NLopt", std::string("stopped before the first evaluation: ") + stopReason(code));
  result.stop_reason = stopReason(code);
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

std::vector<std::vector<double>> latinHypercube(size_t dimension, int count, uint64_t seed) {
  std::vector<std::vector<double>> points(static_cast<size_t>(std::max(0, count)), std::vector<double>(dimension));
  if (points.empty()) return points;
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // [0, 1), 53 bits
  std::vector<int> strata(points.size());
  for (size_t d = 0; d < dimension; ++d) {
    std::iota(strata.begin(), strata.end(), 0);
    // Fisher-Yates with our own draws: std::shuffle's use of the engine is not specified.
    for (size_t i = strata.size(); i > 1; --i) {
      const auto j = static_cast<size_t>(unit() * static_cast<double>(i));
      std::swap(strata[i - 1], strata[std::min(j, i - 1)]);
    }
    // The sum can round up to `count` itself: keep every coordinate below 1.
    for (size_t k = 0; k < points.size(); ++k)
      points[k][d] = std::min((strata[k] + unit()) / static_cast<double>(points.size()), std::nextafter(1.0, 0.0));
  }
  return points;
}

std::string formatParameters(const TuningParameters& p) {
  std::string margins;
  for (double s : p.margin_scale) margins += (margins.empty() ? "" : " ") + fixed(s, 2);
  return "rho " + fixed(p.rho * 1000, 1) + " mm, alpha " + fixed(p.alpha, 2) + ", v_max " + fixed(p.v_max, 3) +
         " m/s, margins x[" + margins + "]";
}

std::string formatScore(const BatchScore& s) {
  return "reached " + std::to_string(s.arms_reached) + "/" + std::to_string(s.arms_total) + " arms, mean time " +
         (std::isfinite(s.mean_time_to_target) ? fixed(s.mean_time_to_target, 2) + " s" : std::string("n/a")) +
         ", min distance " + (std::isfinite(s.min_distance) ? fixed(s.min_distance * 1000, 1) + " mm" : std::string("n/a")) +
         ", " + std::to_string(s.collisions) + " collision" + (s.collisions == 1 ? "" : "s") + ", cost " +
         fixed(s.cost, 3) + " s";
}

}  // namespace sg::sim
