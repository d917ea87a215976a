// `sphereguard sim`: one scenario with one controller in the kinematic simulation of both
// arms, judged against the real meshes; prints the run's metrics, optionally the per-tick CSV.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "sphereguard/cli/commands.h"
#include "sphereguard/cli/console.h"
#include "sphereguard/cli/setup_options.h"
#include "sphereguard/common/atomic_file.h"
#include "sphereguard/common/error.h"
#include "sphereguard/model/robot_source.h"
#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/sim_setup.h"
#include "sphereguard/sim/simulator.h"

namespace sg::cli {
namespace {

struct SimOptions {
  sim::SimSetupOptions setup;
  std::string scenario;  // "" = same_target (two arms) or sweep (one arm)
  std::string controller = "guarded";
  std::string csv;
  double duration = 0;  // 0 = the config's
};

void runSim(const SimOptions& options) {
  const sim::ControllerKind kind = sim::parseControllerKind(options.controller);
  const sim::SimSetup setup = loadSetup(options.setup);
  const sim::ScenarioSet scenarios(setup.model, setup.simulation);
  warnIfRepulsingAtHome(setup.model, scenarios);
  const sim::Scenario scenario =
      scenarios.parse(!options.scenario.empty() ? options.scenario : scenarios.oneArm() ? "sweep" : "same_target");
  sim::SimulationOptions sim_options = sim::simulationOptionsFor(setup.simulation, options.duration);
  // A CSV shows the whole requested duration, not just until the arms settle.
  if (!options.csv.empty()) sim_options.settle_time = 0;
  const sim::Simulator simulator(setup.model, setup.truth.get());
  auto controller = sim::makeController(kind, setup.model);
  const sim::RunResult result = simulator.run(scenario, *controller, sim_options);
  std::cout << sim::formatRunMetrics(result.metrics);
  if (!options.csv.empty()) {
    writeFileAtomically(options.csv, sim::traceCsv(result.trace));
    std::cout << "per-tick trace: " << options.csv << "\n";
  }
}

}  // namespace

void registerSimCommand(CLI::App& app) {
  auto options = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand("sim", "Simulate the arms on one scenario with one controller");
  cmd->description(
      "Simulate the arms kinematically (q <- q + qdot*dt at the control rate) on one scenario with one\n"
      "controller, and judge the run against the robot's real link meshes (exact distance, FCL):\n"
      "collisions, minimum distance, minimum beta, whether each arm reached its target, time, path\n"
      "length, oscillations, stalls, jerk.\n\n"
      "Scenarios: same_target (both arms to one point between them), crossing[:1-3] (each target on\n"
      "the other arm's side; 1 left high, 2 left low, 3 level), random[:SEED] (a target pair whose\n"
      "straight paths conflict), random:SEED#INDEX (run INDEX of validate's or tune's batch SEED, as\n"
      "their tables name it). Targets and home poses come from the config's simulation: section,\n"
      "or are derived from the arms' home end-effector positions.\n"
      "A one-arm robot is simulated against its own body and links (the ground truth: its link meshes\n"
      "against the body's and against each other's, two joints apart or more). Its scenarios: sweep\n"
      "(home to its mirror image across the x-z plane), toward_body (the tool aimed at the nearest\n"
      "body sphere: the guard must stop it), random[:SEED] and random:SEED#INDEX (targets whose\n"
      "nominal path passes the body or the arm itself).\n"
      "Controllers: none (nominal tracking), paper, guarded (the runtime's two modes), apf (potential field).\n\n"
      "Example:\n"
      "  sphereguard sim --spheres output/demo/spheres.yaml --scenario crossing:2 --controller guarded --csv crossing2.csv\n"
      "  (the URDF and config are the ones the spheres file records; --urdf / --config override them)");
  addSetupOptions(cmd, options->setup, "home poses, targets", false);
  cmd->add_option("--scenario", options->scenario,
                  "same_target | crossing[:1-3] | random[:SEED] | random:SEED#INDEX; one arm: sweep | toward_body | "
                  "random... (default: same_target, one arm: sweep)");
  cmd->add_option("--controller", options->controller, "none | paper | guarded | apf")->capture_default_str();
  cmd->add_option("--csv", options->csv, "Write the per-tick trace as CSV to this file");
  cmd->add_option("--duration", options->duration, "Simulated seconds (default: the config's, 20)");
  cmd->add_option("--geometry", options->setup.geometry, "Ground-truth geometry: collision | visual (default: the model's)");
  cmd->add_option("--coarse-spheres", options->setup.coarse_spheres,
                  "Instead of --spheres, use N mesh-slice spheres per link (needs --config; for testing)");
  cmd->callback([options] { runSim(*options); });
}

}  // namespace sg::cli
