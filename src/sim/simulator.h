#pragma once
// The kinematic simulation of both arms: every tick the planner gives each arm its planned
// twist, the controller turns both into joint velocities, those are limited to the joints'
// velocity limits and integrated (q ← q + q̇·dt) within the position limits, and the real
// meshes' distance is recorded as ground truth.
#include <array>

#include "sphereguard/config/control_model.h"
#include "sphereguard/sim/mesh_ground_truth.h"
#include "sphereguard/sim/metrics.h"
#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/sim_controller.h"
#include "sphereguard/sim/sphere_gap.h"
#include "sphereguard/sim/trace.h"

namespace sg::sim {

struct SimulationOptions {
  double duration = 20.0;           // [s] at most
  PlannerParameters planner;
  // Stop early once both arms have stayed within tolerance for this long (0: never).
  double settle_time = 1.0;
  MetricsParameters metrics;
  // true: the trace holds the exact mesh distance at every tick (sim, the report's runs).
  // false: only what the metrics need, the run's minimum distance and every contact. After
  // the run the ticks are visited in order of a cheap lower bound of their distance, and
  // only those that could beat the smallest distance found, or touch, are computed exactly;
  // the other ticks keep +inf. Same metrics from a fraction of the mesh queries (batches:
  // validate, tune).
  bool trace_every_distance = true;
};

// A run's options as a robot config's simulation section sets them: its planner, its target
// tolerance, its duration unless `duration` > 0 overrides it.
SimulationOptions simulationOptionsFor(const SimulationConfig& config, double duration = 0);

struct RunResult {
  Trace trace;
  RunMetrics metrics;
};

class Simulator {
 public:
  // `truth` may be null (no mesh ground truth: true_distance stays +inf). Both must outlive
  // the simulator.
  Simulator(const config::ControlModel& model, const MeshGroundTruth* truth);

  double dt() const { return dt_; }
  RunResult run(const Scenario& scenario, SimController& controller, const SimulationOptions& options) const;

 private:
  const config::ControlModel* model_;
  const MeshGroundTruth* truth_;
  SphereGapEvaluator spheres_;
  double dt_;
};

// Scales q̇ uniformly so that no joint exceeds its velocity limit (direction kept); joints
// without a limit (0) are not limited.
void limitJointVelocity(const kin::Chain& chain, Eigen::VectorXd& qdot);

}  // namespace sg::sim
