#pragma once
// Whether the controller already repels at the arms' home pose: a sphere pair inside its
// influence (β < 1) before anything moves. Then every scenario starts with repulsion, the
// arms brake or back away from the first tick, and validate/tune numbers mean little (seen
// on Baxter with body spheres on: one torso sphere of 1 m radius held every arm sphere).
#include <optional>
#include <string>

#include "sphereguard/config/control_model.h"
#include "sphereguard/sim/scenario.h"

namespace sg::sim {

struct HomeRepulsion {
  double beta = 0;          // β of the closest pair at home (< 1)
  double gap = 0;           // its sphere surface gap d − r_i − r_j [m] (negative: overlap)
  std::string sphere_a;     // "left sphere 3 (link left_upper_shoulder)"
  std::string sphere_b;     // "right sphere 0 (...)" or "body sphere 2 (link torso)"
};

// The pair the runtime controller (the model's own mode and pairs) finds closest at home,
// when its β < 1; nullopt when nothing repels at rest.
std::optional<HomeRepulsion> repulsionAtHome(const config::ControlModel& model, const ScenarioSet& scenarios);

// One line for the warnings of sim, validate and tune.
std::string homeRepulsionWarning(const HomeRepulsion& repulsion);

}  // namespace sg::sim
