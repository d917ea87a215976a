// `sphereguard validate`: every controller on the standard scenarios and a seeded random
// batch, judged against the real meshes; fails (exit 12) when `guarded` lets them touch.
// `sphereguard audit`: is the sphere model conservative against the meshes?
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <mutex>
#include <string>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/console.h"
#include "sphereguard/cli/exit_codes.h"
#include "sphereguard/cli/provenance.h"
#include "sphereguard/cli/setup_options.h"
#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/report/report_requests.h"
#include "sphereguard/sim/conservativeness_audit.h"
#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/sim_setup.h"
#include "sphereguard/sim/validation.h"

namespace sg::cli {
namespace {

struct ValidateOptions {
  sim::SimSetupOptions setup;
  int batch = 200;
  uint64_t seed = 1;
  int threads = 2;
  std::string json;
  double duration = 0;
  std::string out;        // report folder ("" = the folder of --spheres)
  bool no_report = false;
  bool no_sequential_check = false;
};

// --coarse-spheres: validate and audit only (a testing aid).
void addCoarseOption(CLI::App* cmd, sim::SimSetupOptions& setup) {
  cmd->add_option("--geometry", setup.geometry, "Ground-truth geometry: collision | visual (default: the model's)");
  cmd->add_option("--coarse-spheres", setup.coarse_spheres,
                  "Instead of --spheres, use N mesh-slice spheres per link (needs --config; for testing)");
}

void runValidate(const ValidateOptions& options) {
  if (options.batch < 0) throw Error(ErrorKind::Usage, "--batch", std::to_string(options.batch), "must be >= 0");
  if (options.threads < 1) throw Error(ErrorKind::Usage, "--threads", std::to_string(options.threads), "must be >= 1");
  const sim::SimSetup setup = loadSetup(options.setup);
  const sim::ScenarioSet set(setup.model, setup.simulation);
  warnIfRepulsingAtHome(setup.model, set);
  const std::vector<sim::Scenario> scenarios = set.standardAndRandom(options.seed, options.batch);

  sim::ValidationOptions v;
  v.batch = options.batch;
  v.seed = options.seed;
  v.threads = options.threads;
  v.simulation = sim::simulationOptionsFor(setup.simulation, options.duration);
  v.sequential_check = !options.no_sequential_check;
  v.progress = [](const std::string& line) { std::cerr << line << std::endl; };
  std::cout << "validate: " << scenarios.size() << " scenarios (" << set.standardSet().size() << " standard, "
            << options.batch << " random, seed " << options.seed << ") x " << v.controllers.size()
            << " controllers on " << options.threads << " threads, ground truth: " << setup.truth->pairCount()
            << " mesh pairs (" << robot::geometryKindName(setup.geometry) << ")"
            << (v.sequential_check ? "; and a sequential check of each scenario" : "") << std::endl;
  const sim::ValidationResult result = sim::runValidation(setup.model, setup.truth.get(), scenarios, v);
  std::cout << sim::comparisonTable(result);
  std::cout << sim::smoothnessTable(result);
  std::cout << "wall time: " << result.wall_seconds << " s\n";
  if (!options.json.empty()) {
    writeFileAtomically(options.json, sim::validationJson(result));
    std::cout << "results: " << options.json << "\n";
  }
  if (!options.no_report) {
    // The pictures of the standard scenarios for every controller, beside any fit section.
    const std::filesystem::path out = options.out.empty() ? report::defaultReportOut(options.setup.spheres) : std::filesystem::path(options.out);
    printReportFiles(report::writeSimReportFor(
        setup, set.standardSet(), v.controllers, v.simulation, out, &result,
        report::simProvenance(runProvenance(), setup, options.setup.spheres, std::to_string(options.seed))));
  }
  const sim::ControllerSummary* guarded = result.find(sim::ControllerKind::Guarded);
  if (guarded != nullptr && guarded->collisions > 0) {
    std::string first;
    for (const auto& r : result.runs)
      if (r.controller == "guarded" && r.collision_ticks > 0) {
        first = r.scenario;
        break;
      }
    throw Error(ErrorKind::Validation, options.setup.spheres.string(), "guarded",
                "the real meshes touched in " + std::to_string(guarded->collisions) + " of " +
                    std::to_string(guarded->runs) + " runs (first: " + first + ")");
  }
}

struct AuditCommandOptions {
  sim::SimSetupOptions setup;
  sim::AuditOptions audit;
};

void runAudit(const AuditCommandOptions& options) {
  const sim::SimSetup setup = loadSetup(options.setup);
  const sim::AuditResult result = sim::auditConservativeness(setup.model, *setup.truth, options.audit);
  std::cout << sim::formatAudit(result);
  if (result.violations > 0) commandExitStatus() = exitCodeOf(ErrorKind::Validation);
}

}  // namespace

void registerValidateCommand(CLI::App& app) {
  auto options = std::make_shared<ValidateOptions>();
  auto* cmd = app.add_subcommand("validate", "Compare all controllers in simulation against the real meshes");
  cmd->description(
      "Run the standard scenarios (same_target, crossing 1-3; one arm: sweep, toward_body) and a seeded\n"
      "batch of random conflicting target pairs (one arm: targets whose path passes its body or itself)\n"
      "for every controller (none, paper, guarded, apf), on a pool of threads with results\n"
      "independent of the thread count, and judge each run against the robot's real link meshes.\n"
      "Prints the comparison table (one row per controller) and exits with code 12 when the guarded\n"
      "controller let the real meshes touch in any run. Draws the standard scenarios into the report\n"
      "(OUT/report/index.html, simulation section) unless --no-report.\n\n"
      "Sequential check (unless --no-sequential-check): a controller that only changes each arm's\n"
      "speed along its planned path can at best let one arm pass before the other. Each scenario is\n"
      "also run in that order with no avoidance (one arm to its target while the other waits at home,\n"
      "then the other); where neither order is free of contact the paths block each other, and the\n"
      "column success(seq) gives each controller's success rate on the scenarios that have an order.\n"
      "A one-arm robot's scenario counts as solvable when its arm, with no avoidance, gets there\n"
      "without touching its body or itself.\n\n"
      "Example:\n"
      "  sphereguard validate --spheres output/demo/spheres.yaml --batch 200 --json output/demo/validate.json\n"
      "  (the URDF and config are the ones the spheres file records; --urdf / --config override them)");
  addSetupOptions(cmd, options->setup, "home poses, targets", false);
  addCoarseOption(cmd, options->setup);
  cmd->add_option("--batch", options->batch, "Number of random scenarios")->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the random batch")->capture_default_str();
  cmd->add_option("--threads", options->threads, "Worker threads")->capture_default_str();
  cmd->add_option("--json", options->json, "Write the summary and every run's metrics as JSON");
  cmd->add_option("--duration", options->duration, "Simulated seconds per run (default: the config's, 20)");
  cmd->add_option("--out", options->out, "Folder of the report, OUT/report/ (default: the folder of --spheres)");
  cmd->add_flag("--no-report", options->no_report, "Do not draw the simulation report");
  cmd->add_flag("--no-sequential-check", options->no_sequential_check,
                "Skip the sequential check (four runs of controller none per scenario)");
  cmd->callback([options] { runValidate(*options); });

  auto audit = std::make_shared<AuditCommandOptions>();
  auto* acmd = app.add_subcommand("audit", "Check that the sphere model never claims more clearance than the meshes");
  acmd->description(
      "Over random configurations of both arms (each joint uniform in its limits), compare the sphere\n"
      "model's gap (min over left x right sphere pairs of |p_i - p_j| - r_i - r_j) with the exact\n"
      "distance between the arms' real link meshes. A conservative model never exceeds it. Prints the\n"
      "number of violations (gap > distance + 0.1 mm) and the worst case; exits with code 12 on any.\n\n"
      "Example:\n"
      "  sphereguard audit --spheres output/demo/spheres.yaml");
  addSetupOptions(acmd, audit->setup, "arms (with --coarse-spheres)", false);
  addCoarseOption(acmd, audit->setup);
  acmd->add_option("--configurations", audit->audit.configurations, "Random configurations")->capture_default_str();
  acmd->add_option("--seed", audit->audit.seed, "Seed")->capture_default_str();
  acmd->add_option("--threads", audit->audit.threads, "Worker threads")->capture_default_str();
  acmd->callback([audit] { runAudit(*audit); });
}

}  // namespace sg::cli
