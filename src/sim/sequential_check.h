#pragma once
// Whether a scenario can be solved by timing alone. A speed-scaling controller (DESIGN 2.6)
// keeps both planned paths and only changes how fast each arm moves along its own, so at
// best it lets one arm pass before the other. This check runs that order with no avoidance
// at all (controller `none`): one arm goes to its target while the other waits at home, then
// the other goes while the first stays where it ended. Neither order free of mesh contact
// means the paths block each other (one arm's parked pose lies on the other's path), and a
// speed-only controller will not bring both arms in. validate reports each controller's
// success rate on the scenarios that have an order as well as on all of them, so such runs
// are not read as the controller's failures. (An interleaving with both arms midway may still exist; "no
// sequential order" is what is claimed, nothing more.)
#include <string>

#include "sphereguard/sim/scenario.h"
#include "sphereguard/sim/simulator.h"

namespace sg::sim {

// Alone: a one-arm robot's scenario that its arm, with no avoidance, completes without
// contact (with its body or itself): the one-arm meaning of "solvable".
enum class SequentialOrder { LeftFirst, RightFirst, Neither, Alone };

const char* sequentialOrderName(SequentialOrder order);  // "left_first" | "right_first" | "neither" | "alone"

// Tries left first, then right first. `options` as for the scenario's runs (duration, planner,
// tolerance); the mesh distance is taken only where it decides contact.
SequentialOrder sequentialOrder(const Simulator& simulator, const config::ControlModel& model, const Scenario& scenario,
                                const SimulationOptions& options);

}  // namespace sg::sim
