#include "sphereguard/sim/sequential_check.h"

#include <optional>

#include "sphereguard/sim/sim_controller.h"

namespace sg::sim {
namespace {

// A goal that keeps arm `arm` where it is at q: its tool position and orientation there.
PlannerGoal parkedAt(const config::ControlModel& model, int arm, const Eigen::VectorXd& q) {
  const kin::Chain& chain = model.arms[static_cast<size_t>(arm)].chain;
  kin::ChainPose pose(chain.dof());
  chain.forward(q, pose);
  PlannerGoal goal;
  goal.waypoints = {pose.tip.translation()};
  goal.orientation = pose.tip.linear();
  return goal;
}

// Arm `moving` to its goal, the other held at its start: the moving arm's final joint
// positions when it arrived without mesh contact, nullopt otherwise.
std::optional<Eigen::VectorXd> leg(const Simulator& simulator, const config::ControlModel& model,
                                   const Scenario& scenario, int moving, const SimulationOptions& options) {
  const int parked = 1 - moving;
  Scenario one = scenario;
  one.goals[parked] = parkedAt(model, parked, scenario.home[parked]);
  auto controller = makeController(ControllerKind::None, model);
  const RunResult result = simulator.run(one, *controller, options);
  if (result.trace.samples.empty() || result.metrics.collision_events > 0 || !result.metrics.arms[moving].reached)
    return std::nullopt;
  return result.trace.samples.back().q[moving];
}

bool inOrder(const Simulator& simulator, const config::ControlModel& model, const Scenario& scenario, int first,
             const SimulationOptions& options) {
  const std::optional<Eigen::VectorXd> first_end = leg(simulator, model, scenario, first, options);
  if (!first_end) return false;
  Scenario second = scenario;
  second.home[first] = *first_end;
  return leg(simulator, model, second, 1 - first, options).has_value();
}

}  // namespace

const char* sequentialOrderName(SequentialOrder order) {
  switch (order) {
    case SequentialOrder::LeftFirst: return "left_first";
    case SequentialOrder::RightFirst: return "right_first";
    case SequentialOrder::Alone: return "alone";
    case SequentialOrder::Neither: return "neither";
  }
  return "neither";
}

SequentialOrder sequentialOrder(const Simulator& simulator, const config::ControlModel& model, const Scenario& scenario,
                                const SimulationOptions& options) {
  SimulationOptions quiet = options;
  quiet.trace_every_distance = false;  // contact is all that counts
  if (config::isPaddedOneArm(model))
    return leg(simulator, model, scenario, 0, quiet) ? SequentialOrder::Alone : SequentialOrder::Neither;
  if (inOrder(simulator, model, scenario, 0, quiet)) return SequentialOrder::LeftFirst;
  if (inOrder(simulator, model, scenario, 1, quiet)) return SequentialOrder::RightFirst;
  return SequentialOrder::Neither;
}

}  // namespace sg::sim
