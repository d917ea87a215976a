#pragma once
// What to fit on a robot, decided from what the user asked (flags) and the robot config:
// the arms (the config's, else proposed from the URDF), the body links (everything else
// with geometry unless excluded), the sphere budget, method, seed and geometry kind, and
// the check that every link to fit has geometry that loaded.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/fit/robot_fitter.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::fit {

// The fit's own flags; an empty or absent field means "the config's, else the default".
struct FitRequest {
  std::string geometry;                  // collision | visual
  std::string method;                    // a FitMethod name
  std::string objective;                 // a FitObjective name
  std::optional<double> max_protrusion;  // [m]
  std::optional<int> spheres_per_arm, spheres_per_link, spheres_total;  // at most one budget
  std::optional<double> tolerance;
  std::optional<uint64_t> seed;
  int threads = 0;                       // worker threads, 0: every core (as RobotFitOptions)
  bool mirror = false;
  bool allow_missing_meshes = false;     // fit a link without its broken elements (a warning each)
  std::vector<std::string> links;        // fit only these links
};

struct FitPlan {
  RobotFitOptions options;
  std::vector<robot::ArmSpec> arms;      // as the config gives them or as they were proposed
  std::vector<std::string> said;         // what the plan chose on its own (proposed arms, body links, budget)
  std::vector<std::string> warnings;     // elements left out (allow_missing_meshes)
};

// Throws sg::Error: Usage (more than one budget, a budget not positive), Arm (no config and
// no arm found), Mesh or Geometry (an element of a fitted link did not load, a named link
// without geometry), and the URDF's link lookup errors for an unknown --links entry.
FitPlan planRobotFit(const FitRequest& request, const robot::RobotModel& model,
                     const std::optional<robot::RobotConfig>& config);

// ", objective balanced, protrusion cap 0.3 x cylinder radius" (or "... cap 20.0 mm"); empty
// for the cylinder method, which has no objective.
std::string describeObjective(const RobotFitOptions& options);

}  // namespace sg::fit
