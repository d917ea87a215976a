#pragma once
// Per-robot settings (configs/*.yaml): which links form the arms, which geometry to fit,
// sphere budgets, margins and controller parameters. Parsed strictly: an unknown key, a
// value of the wrong type or out of range is an sg::Error(RobotConfig) naming the file and
// the key ("configs/panda.yaml: fit.spheres_per_arm: must be a positive integer").
//
// Format (every key but `arms` is optional):
//
//   robot: panda                 # display name
//   urdf: ../robots/panda.urdf   # relative to this file; the CLI's --urdf wins
//   geometry: collision          # collision | visual (what the spheres must cover)
//   arms:                        # name → base link, tip link, optional tool frame
//     left:  {base: torso, tip: left_hand, tool: left_gripper}
//     right: {base: torso, tip: right_hand}
//   body_links: [head]           # links outside the arms' chains fitted on their own: static body
//                                # spheres, or riding on the arm frame they hang from (fingers)
//   exclude_links: [pedestal]    # links with geometry left unfitted (all others are fitted)
//   repulsion_threshold: 0.05    # rho [m]: surface distance where repulsion starts
//   margin: 0.025                # default sphere margin [m]; rho/2 when absent
//   link_margins: {left_hand: 0.03}
//   acceleration_limits: 8       # [rad/s², m/s²] every arm joint, or a map joint → limit;
//                                #   default max_velocity / 0.25 s (kin::defaultAcceleration)
//   fit:
//     method: optimized          # optimized | cylinder (the paper's cylinder model)
//     spheres_per_arm: 10        # at most one of spheres_per_arm / spheres_per_link /
//     spheres_per_link: 8        #   spheres_total / tolerance
//     spheres_total: 88
//     tolerance: 0.3             # smallest count whose excess ratio is below this
//     link_spheres: {panda_link0: 12}   # per-link budgets, override the above
//     links: [panda_link1]       # links to fit (default: every arm link with geometry)
//     mirror: false              # fit one arm and mirror it onto the other (two arms)
//     seed: 1
//   controller:                  # the keys of the control-point YAML's controller map but rho
//     rate_hz: 50                # (which is repulsion_threshold above); read by
//     v_max: 0.25                # config::readControllerParameters, defaults as shown
//     alpha: 6
//     damping: 0.05
//     mode: guarded              # paper | guarded
//     beta_guard: 0.3            # in (0, 1]
//     guard_clearance: 0.0       # [m]
//     nullspace: false           # older name null_space_repulsion (one of the two)
//     all_active_pairs: false
//     intra_arm_pairs: false     # default absent: on for a one-arm robot, off for two arms
//     body_pairs: true           # default absent: on in guarded mode, off in paper mode
//     yielding: true
//     yield_rule: frees_sooner   # priority | nearer_target | frees_sooner
//     yield_arm: right           # one of `arms` (the arm that yields under priority)
//     yield_after: 1.0           # [s] of mutual blocking before one arm yields
//     yield_speed: 0.1           # [m/s] of the yielding arm's tool frame
//   simulation: {...}            # kept as YAML text for the simulation module
//   tuning: {...}                # kept as YAML text for the tuner
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::robot {

struct ArmSpec {
  std::string name;         // "left", "right", ...
  std::string base;         // base link
  std::string tip;          // tip link
  std::string tool;         // tool frame link, "" when the tip is the tool
};

// How a link's spheres are made: the optimized fit (fit/link_fitter.h) or the paper's
// cylinder model. The one type of the concept; fit uses it as fit::FitMethod.
enum class FitMethod { Optimized, Cylinder };
const char* fitMethodName(FitMethod method);        // "optimized" | "cylinder"
FitMethod parseFitMethod(const std::string& name);  // the same; throws sg::Error(Usage) naming --method

// What the optimized fit minimizes (fit/link_fitter.h). Volume: the union's volume outside
// the link. Protrusion: the same with a stiff price on whatever reaches past the protrusion
// cap (a sphere that far proud of the surface sets repulsion off that much early). Balanced:
// a milder price, trading a little volume for much less protrusion.
enum class FitObjective { Volume, Protrusion, Balanced };
const char* fitObjectiveName(FitObjective objective);        // "volume" | "protrusion" | "balanced"
FitObjective parseFitObjective(const std::string& name);     // the same; throws sg::Error(Usage) naming --objective

struct FitSettings {
  FitMethod method = FitMethod::Optimized;
  FitObjective objective = FitObjective::Balanced;
  std::optional<double> max_protrusion;     // [m] the protrusion cap; unset: per link, from its size
  // At most one of these four is set; none set leaves the choice to the fitter.
  std::optional<int> spheres_per_arm;
  std::optional<int> spheres_per_link;
  std::optional<int> spheres_total;
  std::optional<double> tolerance;
  std::map<std::string, int> link_spheres;  // per-link budgets (override)
  std::vector<std::string> links;           // explicit links to fit; empty = all arm links with geometry
  bool mirror = false;
  int seed = 1;
};

struct RobotConfig {
  std::filesystem::path file;                 // where it was read from
  std::string robot;                          // display name ("" when absent)
  std::optional<std::filesystem::path> urdf;  // already resolved against the file's folder
  GeometryKind geometry = GeometryKind::Collision;
  std::vector<ArmSpec> arms;                  // in file order
  std::vector<std::string> body_links;
  // Links with geometry that are not fitted (a pedestal the arms cannot reach, a sensor
  // head); every other link with geometry outside the arms is fitted as a body link.
  std::vector<std::string> exclude_links;
  double repulsion_threshold = 0.05;
  std::optional<double> margin;
  std::map<std::string, double> link_margins;
  // Joint acceleration limits [rad/s² or m/s²] (`acceleration_limits`: one number for every
  // arm joint, or a map joint → number). URDF has none; a joint without one gets
  // kin::defaultAcceleration of its velocity limit.
  std::optional<double> acceleration_limit;
  std::map<std::string, double> joint_accelerations;
  FitSettings fit;
  config::ControllerParameters controller;   // controller.rho = repulsion_threshold
  // Whether the config sets controller.intra_arm_pairs: unset, a one-arm robot compares its
  // own links (its body and itself are all it can hit), a two-arm robot does not.
  bool intra_arm_pairs_given = false;
  std::string simulation_yaml;                // "" when absent
  std::string tuning_yaml;

  double defaultMargin() const { return margin.value_or(repulsion_threshold / 2); }
  double marginOf(const std::string& link) const {
    auto it = link_margins.find(link);
    return it == link_margins.end() ? defaultMargin() : it->second;
  }
  double accelerationOf(const std::string& joint, double max_velocity) const {
    auto it = joint_accelerations.find(joint);
    if (it != joint_accelerations.end()) return it->second;
    return acceleration_limit.value_or(kin::defaultAcceleration(max_velocity));
  }
  const ArmSpec* findArm(const std::string& name) const;
};

RobotConfig loadRobotConfig(const std::filesystem::path& path);
// From YAML text; `file` names it in messages and anchors a relative `urdf:`.
RobotConfig parseRobotConfig(const std::string& yaml, const std::filesystem::path& file);

// Checks the config's link names against a loaded robot (arms build as chains, body/margin/
// fit links exist). Throws sg::Error(Arm) for an arm whose base, tip or tool link does not
// exist or that is not a chain, sg::Error(RobotConfig) for the other keys; both name the key.
void checkRobotConfigAgainst(const RobotConfig& config, const RobotModel& model);

}  // namespace sg::robot
