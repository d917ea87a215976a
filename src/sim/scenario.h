#pragma once
// The scenarios every controller is compared on (DESIGN 2.7): `same_target` (both arms to
// one point between them), `crossing` (each target on the other arm's side, variants 1-3:
// high, low, mid) and `random` (a seeded batch of target pairs whose straight
// end-effector paths conflict). A one-arm robot (its model's second arm the placeholder,
// config::isPlaceholderArm) has its own: `sweep` (home to its mirror image across the x-z
// plane), `toward_body` (the tool aimed at the nearest body sphere: the guard must stop it)
// and `random` (targets whose nominal path passes within conflict_distance of the body or
// of the arm's own spheres without running into them); the placeholder stays at rest. Targets come from the config's `simulation:` section or,
// when absent, from the arms' home end-effector positions; the home from the config or,
// when absent, from searchHomePose (home_search.h). Everything is deterministic.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sphereguard/config/control_model.h"
#include "sphereguard/sim/joint_sampling.h"  // clampToLimits, for the users of scenarios
#include "sphereguard/sim/planner.h"
#include "sphereguard/sim/simulation_config.h"
#include "sphereguard/sim/sphere_gap.h"

namespace sg::sim {

struct Scenario {
  std::string name;                     // "same_target", "crossing:2", "random:7#3"
  std::array<Eigen::VectorXd, 2> home;  // start joint positions per arm
  std::array<PlannerGoal, 2> goals;     // per arm
};

class ScenarioSet {
 public:
  // Throws sg::Error(RobotConfig) when a configured home pose has the wrong joint count.
  // Without a configured home for an arm it searches one (a few ms to a second).
  ScenarioSet(const config::ControlModel& model, SimulationConfig config);

  const SimulationConfig& config() const { return config_; }
  const std::array<Eigen::VectorXd, 2>& home() const { return home_; }
  const std::array<Eigen::Isometry3d, 2>& homeTool() const { return home_tool_; }
  // Where the home came from: "configured (simulation.home)" or the home search's note
  // (home_search.h) for arms the config gives none.
  const std::string& homeNote() const { return home_note_; }

  bool oneArm() const { return one_arm_; }
  Scenario sameTarget() const;           // two arms
  Scenario crossing(int variant) const;  // two arms. 1: left high / right low, 2: left low / right high, 3: level
  int crossingVariants() const;
  Scenario sweep() const;                // one arm
  Scenario towardBody() const;           // one arm
  // Run `index` of the seeded random batch: target joints sampled around home, kept when the
  // two straight EE paths come within conflict_distance and both home and target poses
  // keep the sphere clearance (from each other and from the body; with body spheres, each
  // arm alone must also reach its target on the nominal path without entering them).
  // Throws sg::Error(Usage) when no such pair is found, saying how many draws failed which
  // test and which setting to change.
  Scenario random(uint64_t seed, int index) const;

  std::vector<Scenario> standardSet() const;  // same_target, crossing:1..N (one arm: sweep, toward_body)
  std::vector<Scenario> randomBatch(uint64_t seed, int count) const;
  std::vector<Scenario> standardAndRandom(uint64_t seed, int count) const;  // standardSet, then randomBatch
  // Whether arm `arm`, alone, reaches `target` from home with the nominal planner within the
  // configured duration (joint limits enforced).
  bool reachable(int arm, const Eigen::Vector3d& target) const;
  // "same_target" | "crossing" (= crossing:1) | "crossing:N" | "random" (seed 1) | "random:SEED"
  // (one arm: "sweep" | "toward_body" | "random...").
  // Throws sg::Error(Usage) for anything else.
  Scenario parse(const std::string& spec) const;

 private:
  Scenario withTargets(std::string name, const Eigen::Vector3d& left, const Eigen::Vector3d& right) const;
  // Drives arm `arm` alone from home toward `target` with the nominal planner: whether it gets
  // there, and (with `body_check`) without its spheres entering the body's (one arm: nor each
  // other's), the smallest such gap on the way in `closest` when given.
  bool driveAlone(int arm, const Eigen::Vector3d& target, const SphereGapEvaluator* body_check,
                  double* closest = nullptr) const;
  Scenario randomOneArm(uint64_t seed, int index, std::mt19937_64& rng) const;
  void requireTwoArms(const std::string& scenario) const;
  void requireOneArm(const std::string& scenario) const;

  const config::ControlModel* model_;
  SimulationConfig config_;
  std::array<Eigen::VectorXd, 2> home_;
  std::array<Eigen::Isometry3d, 2> home_tool_;
  std::string home_note_;
  bool one_arm_ = false;
};


}  // namespace sg::sim
