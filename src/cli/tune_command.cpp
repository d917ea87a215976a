// `sphereguard tune`: ρ, α, V_max and the per-link margins chosen by optimizing over a batch
// of simulated conflicting scenarios, checked on a held-out batch, written as a tuned
// control-point YAML.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/console.h"
#include "sphereguard/cli/setup_options.h"
#include "sphereguard/common/error.h"
#include "sphereguard/config/control_document.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/report/report_requests.h"
#include "sphereguard/report/tuning_report.h"
#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/sim_setup.h"
#include "sphereguard/sim/tuner.h"
#include "sphereguard/sim/tuning_config.h"
#include "sphereguard/sim/tuning_plan.h"

namespace sg::cli {
namespace {

struct TuneOptions {
  sim::SimSetupOptions setup;
  std::string out;
  sim::TuningOverrides overrides;
  uint64_t seed = 1;
  std::optional<uint64_t> holdout_seed;
  int threads = 2;
  double duration = 0;
  std::string report_out;
  bool no_report = false;
};

sim::TuningConfig tuningConfig(const TuneOptions& options, const sim::SimSetup& setup) {
  sim::TuningConfig config;
  if (setup.robot_config)
    config = sim::parseTuningConfig(setup.robot_config->tuning_yaml, setup.robot_config->file.string());
  return sim::withOverrides(config, options.overrides);
}

void printComparison(const std::string& batch, const sim::BatchScore& defaults, const sim::BatchScore& tuned) {
  std::cout << "  " << batch << "\n    defaults: " << sim::formatScore(defaults) << "\n    tuned:    "
            << sim::formatScore(tuned) << "\n";
}

void runTune(const TuneOptions& options) {
  if (options.threads < 1) throw Error(ErrorKind::Usage, "--threads", std::to_string(options.threads), "must be >= 1");
  const sim::SimSetup setup = loadSetup(options.setup);
  const sim::TuningConfig config = tuningConfig(options, setup);
  const sim::ScenarioSet set(setup.model, setup.simulation);
  warnIfRepulsingAtHome(setup.model, set);
  const sim::TuningPlan plan =
      sim::planTuning(setup, set, config, options.seed, options.holdout_seed, options.threads, options.duration);
  sim::TuningOptions tuning = plan.tuning;
  const std::vector<sim::Scenario>& training = plan.training;
  const std::vector<sim::Scenario>& holdout = plan.holdout;
  std::cout << sim::describeTuningPlan(plan, setup.model) << std::endl;
  tuning.progress = [budget = tuning.config.evaluations](const sim::TuningEvaluation& e) {
    std::cout << sim::formatEvaluation(e, budget) << std::endl;
  };
  const sim::TuningResult result = sim::tune(setup.model, setup.truth.get(), training, tuning);
  config::ControlDocument tuned = sim::applyParameters(setup.model, result.groups, result.best);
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

  config::ControlDocument written = tuned;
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
  cmd->add_option("--batch", options->overrides.batch, "Random training scenarios (default: the config's, 30)");
  cmd->add_option("--seed", options->seed, "Seed of the training batch")->capture_default_str();
  cmd->add_option("--holdout-batch", options->overrides.holdout_batch, "Held-out scenarios (default: the config's, 30)");
  cmd->add_option("--holdout-seed", options->holdout_seed, "Seed of the held-out batch (default: seed + 1000003)");
  cmd->add_option("--evaluations", options->overrides.evaluations, "Batches the search may simulate (default: the config's, 60)");
  cmd->add_option("--screening", options->overrides.screening,
                  "Of those, Latin-hypercube points tried before the local search (default: a quarter)");
  cmd->add_option("--clearance", options->overrides.clearance, "Minimum true mesh distance required [m] (default 0.01)");
  cmd->add_option("--training-clearance", options->overrides.training_clearance,
                  "What the search demands on its own batch [m] (default: twice --clearance)");
  cmd->add_option("--algorithm", options->overrides.algorithm, "cobyla (default) | sbplx | neldermead");
  cmd->add_option("--threads", options->threads, "Worker threads")->capture_default_str();
  cmd->add_option("--duration", options->duration, "Simulated seconds per run (default: the config's, 20)");
  cmd->add_option("--geometry", options->setup.geometry, "Ground-truth geometry: collision | visual (default: the model's)");
  cmd->add_option("--report-out", options->report_out, "Folder of the report, OUT/report/ (default: the folder of --out)");
  cmd->add_flag("--no-report", options->no_report, "Do not draw the tuning report");
  cmd->callback([options] { runTune(*options); });
}

}  // namespace sg::cli
