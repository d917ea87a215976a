// `sphereguard tune`: ρ, α, V_max and the per-link margins chosen by optimizing over a batch
// of simulated conflicting scenarios, checked on a held-out batch, written as a tuned
// control-point YAML.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/console.h"
#include "cli/setup_options.h"
#include "common/error.h"
#include "config/control_yaml.h"
#include "model/robot_source.h"
#include "report/report_requests.h"
#include "report/tuning_report.h"
#include "sim/scenario.h"
#include "sim/sim_setup.h"
#include "sim/tuner.h"
#include "sim/tuning_config.h"

namespace sg::cli {
namespace {

struct TuneOptions {
  sim::SimSetupOptions setup;
  std::string out;
  std::optional<int> batch, holdout_batch, evaluations, screening;
  uint64_t seed = 1;
  std::optional<uint64_t> holdout_seed;
  std::optional<double> clearance, training_clearance;
  std::string algorithm;
  int threads = 2;
  double duration = 0;
  std::string report_out;
  bool no_report = false;
};

sim::TuningConfig tuningConfig(const TuneOptions& options, const sim::SimSetup& setup) {
  sim::TuningConfig config;
  if (setup.robot_config)
    config = sim::parseTuningConfig(setup.robot_config->tuning_yaml, setup.robot_config->file.string());
  if (options.batch) config.batch = *options.batch;
  if (options.holdout_batch) config.holdout_batch = *options.holdout_batch;
  if (options.evaluations) config.evaluations = *options.evaluations;
  if (options.screening) config.screening = *options.screening;
  if (options.clearance) config.clearance = *options.clearance;
  if (options.training_clearance) config.training_clearance = *options.training_clearance;
  if (!options.algorithm.empty()) {
    const auto algorithm = sim::tuningAlgorithmFromName(options.algorithm);
    if (!algorithm) throw Error(ErrorKind::Usage, "--algorithm", options.algorithm, "expected cobyla, sbplx or neldermead");
    config.algorithm = *algorithm;
  }
  if (config.batch < 1) throw Error(ErrorKind::Usage, "--batch", std::to_string(config.batch), "must be >= 1");
  if (config.holdout_batch < 0)
    throw Error(ErrorKind::Usage, "--holdout-batch", std::to_string(config.holdout_batch), "must be >= 0");
  if (config.evaluations < 1)
    throw Error(ErrorKind::Usage, "--evaluations", std::to_string(config.evaluations), "must be >= 1");
  if (config.screening && *config.screening < 0)
    throw Error(ErrorKind::Usage, "--screening", std::to_string(*config.screening), "must be >= 0");
  if (config.clearance < 0) throw Error(ErrorKind::Usage, "--clearance", std::to_string(config.clearance), "must be >= 0");
  if (config.searchClearance() < config.clearance)
    throw Error(ErrorKind::Usage, "--training-clearance", std::to_string(config.searchClearance()),
                "must be >= --clearance");
  return config;
}

void printComparison(const std::string& batch, const sim::BatchScore& defaults, const sim::BatchScore& tuned) {
  std::cout << "  " << batch << "\n    defaults: " << sim::formatScore(defaults) << "\n    tuned:    "
            << sim::formatScore(tuned) << "\n";
}

void runTune(const TuneOptions& options) {
  if (options.threads < 1) throw Error(ErrorKind::Usage, "--threads", std::to_string(options.threads), "must be >= 1");
  const sim::SimSetup setup = loadSetup(options.setup);
  sim::TuningOptions tuning;
  tuning.config = tuningConfig(options, setup);
  // A guard that keeps the sphere gaps at least the required clearance keeps the true
  // clearance on any batch (the spheres enclose the meshes), so the search needs no reserve
  // for batches it has not seen: it demands just the clearance (unless told otherwise).
  const bool guard_keeps_clearance = setup.model.controller.mode == config::ControllerMode::Guarded &&
                                     setup.model.controller.guard_clearance >= tuning.config.clearance;
  if (guard_keeps_clearance && !tuning.config.training_clearance) tuning.config.training_clearance = tuning.config.clearance;
  tuning.threads = options.threads;
  tuning.simulation.duration = options.duration > 0 ? options.duration : setup.simulation.duration;
  tuning.simulation.planner = setup.simulation.planner;
  tuning.simulation.metrics.tolerance = setup.simulation.planner.tolerance;

  // Scenarios are drawn once from the untuned model (they depend on the radii, which tuning
  // does not change), so every evaluation sees the same batch.
  const sim::ScenarioSet set(setup.model, setup.simulation);
  warnIfRepulsingAtHome(setup.model, set);
  std::vector<sim::Scenario> training = set.standardSet();
  for (auto& s : set.randomBatch(options.seed, tuning.config.batch)) training.push_back(std::move(s));
  const uint64_t holdout_seed = options.holdout_seed.value_or(options.seed + 1000003);
  if (holdout_seed == options.seed)
    throw Error(ErrorKind::Usage, "--holdout-seed", std::to_string(holdout_seed), "must differ from --seed");
  const std::vector<sim::Scenario> holdout = set.randomBatch(holdout_seed, tuning.config.holdout_batch);

  const auto groups = sim::marginGroups(setup.model);
  std::cout << "tune: " << training.size() << " training scenarios (" << set.standardSet().size() << " standard + "
            << tuning.config.batch << " random, seed " << options.seed << "), " << holdout.size()
            << " held-out (seed " << holdout_seed << "); controller "
            << config::controllerModeName(setup.model.controller.mode) << ", " << tuning.config.evaluations
            << " evaluations (the config's setting, " << tuning.config.screeningCount()
            << " screening points, then a local " << sim::tuningAlgorithmName(tuning.config.algorithm)
            << " search) over rho, alpha, v_max and "
            << groups.size() << " margin scales; required: no contact, clearance >= "
            << tuning.config.clearance * 1000 << " mm (the search demands " << tuning.config.searchClearance() * 1000
            << " mm on its batch";
  if (guard_keeps_clearance)
    std::cout << ": the guard keeps sphere gaps >= " << setup.model.controller.guard_clearance * 1000 << " mm";
  std::cout << ")" << std::endl;
  const int budget = tuning.config.evaluations;
  tuning.seed = options.seed;
  tuning.progress = [budget](const sim::TuningEvaluation& e) {
    char head[48];
    std::snprintf(head, sizeof head, "  eval %3d/%d %-7s ", e.index, budget,
                  e.index == 1 ? "start" : e.screening ? "screen" : "local");
    std::cout << head << sim::formatParameters(e.parameters) << "\n      -> " << sim::formatScore(e.score)
              << (e.score.feasible ? "" : "  [infeasible]") << (e.best_so_far ? "  [best]" : "") << std::endl;
  };
  const sim::TuningResult result = sim::tune(setup.model, setup.truth.get(), training, tuning);
  config::ControlModel tuned = sim::applyParameters(setup.model, result.groups, result.best);
  model::recordSources(tuned, setup.robot.urdfPath(), setup.robot_config ? setup.robot_config->file : std::filesystem::path(),
                setup.package_dirs, options.out);

  std::cout << "\ntune: " << result.algorithm << " stopped after " << result.evaluations.size() << " evaluations ("
            << result.stop_reason << "), " << result.wall_seconds << " s\n";
  std::cout << "  defaults: " << sim::formatParameters(result.initial) << "\n  tuned:    "
            << sim::formatParameters(result.best) << "\n";
  if (!result.best_score.feasible)
    std::cout << "warning: no evaluated setting met the constraints on the training batch; the least violating is "
                 "written\n";
  std::cout << "checking on the held-out batch..." << std::endl;
  const sim::BatchScore holdout_default = sim::evaluateBatch(setup.model, setup.truth.get(), holdout, tuning);
  const sim::BatchScore holdout_tuned = sim::evaluateBatch(tuned, setup.truth.get(), holdout, tuning);
  printComparison("training (" + std::to_string(training.size()) + " scenarios):", result.initial_score, result.best_score);
  printComparison("held-out (" + std::to_string(holdout.size()) + " scenarios, never seen by the search):",
                  holdout_default, holdout_tuned);

  config::ControlModel written = tuned;
  config::dropPlaceholderArms(written);  // a one-arm robot's simulation placeholder is no arm of the file
  config::writeControlYaml(options.out, written);
  std::cout << "wrote the tuned control-point YAML: " << options.out << "\n";
  if (!options.no_report) {
    report::TuningReportInput input;
    input.result = &result;
    input.holdout_default = holdout_default;
    input.holdout_tuned = holdout_tuned;
    input.holdout_runs = static_cast<int>(holdout.size());
    input.clearance = tuning.config.clearance;
    input.title = setup.model.robot_name + " tuning";
    const std::filesystem::path out = options.report_out.empty() ? report::defaultReportOut(options.out) : std::filesystem::path(options.report_out);
    const report::ReportFiles files = report::writeTuningReport(input, out / "report");
    std::cout << "report: " << files.index.string() << "\n";
  }
  if (holdout_tuned.collisions > 0 || !holdout_tuned.feasible)
    throw Error(ErrorKind::Validation, options.out, "held-out batch",
                "the tuned setting missed the constraints (" + sim::formatScore(holdout_tuned) + ")");
}

}  // namespace

void registerTuneCommand(CLI::App& app) {
  auto options = std::make_shared<TuneOptions>();
  auto* cmd = app.add_subcommand("tune", "Choose rho, alpha, V_max and the margins by optimizing over simulated scenarios");
  cmd->description(
      "Search the repulsion threshold rho, the sigmoid's alpha and V_max and one margin scale per link\n"
      "position (the k-th link of every arm shares one) within the bounds of the config's tuning:\n"
      "section: the model's own setting first, then --screening points of a Latin hypercube over the\n"
      "bounds (seeded by --seed), then a derivative-free local NLopt search from the best point so\n"
      "far. Progress is printed per evaluation. Each evaluation simulates the training batch (the\n"
      "standard scenarios plus --batch random ones) with the model's controller, judged on the real\n"
      "meshes. Objective: the mean time each arm takes to reach its target (an arm that does not\n"
      "reach counts the whole run plus its remaining travel). Constraint: no mesh contact and a true\n"
      "clearance in every run (the search demands --training-clearance, twice --clearance by default, on\n"
      "its batch so that the result keeps --clearance on others; just --clearance when the model's guard\n"
      "keeps sphere gaps of at least --clearance, controller.guard_clearance). The result is checked\n"
      "on a held-out batch (other seed) beside the defaults, and written as a control-point YAML the\n"
      "runtime loads unchanged.\n"
      "Exits with code 12 when the tuned setting misses the constraints on the held-out batch.\n\n"
      "Example:\n"
      "  sphereguard tune --spheres output/demo/control_points.yaml --out output/demo/tuned.yaml --batch 30 --seed 1\n"
      "  (the URDF and config are the ones the spheres file records; --urdf / --config override them)");
  addSetupOptions(cmd, options->setup, "simulation and tuning sections", true);
  cmd->add_option("--out", options->out, "The tuned control-point YAML (written atomically)")->required();
  cmd->add_option("--batch", options->batch, "Random training scenarios (default: the config's, 30)");
  cmd->add_option("--seed", options->seed, "Seed of the training batch")->capture_default_str();
  cmd->add_option("--holdout-batch", options->holdout_batch, "Held-out scenarios (default: the config's, 30)");
  cmd->add_option("--holdout-seed", options->holdout_seed, "Seed of the held-out batch (default: seed + 1000003)");
  cmd->add_option("--evaluations", options->evaluations, "Batches the search may simulate (default: the config's, 60)");
  cmd->add_option("--screening", options->screening,
                  "Of those, Latin-hypercube points tried before the local search (default: a quarter)");
  cmd->add_option("--clearance", options->clearance, "Minimum true mesh distance required [m] (default 0.01)");
  cmd->add_option("--training-clearance", options->training_clearance,
                  "What the search demands on its own batch [m] (default: twice --clearance)");
  cmd->add_option("--algorithm", options->algorithm, "cobyla (default) | sbplx | neldermead");
  cmd->add_option("--threads", options->threads, "Worker threads")->capture_default_str();
  cmd->add_option("--duration", options->duration, "Simulated seconds per run (default: the config's, 20)");
  cmd->add_option("--geometry", options->setup.geometry, "Ground-truth geometry: collision | visual (default: the model's)");
  cmd->add_option("--report-out", options->report_out, "Folder of the report, OUT/report/ (default: the folder of --out)");
  cmd->add_flag("--no-report", options->no_report, "Do not draw the tuning report");
  cmd->callback([options] { runTune(*options); });
}

}  // namespace sg::cli
