#pragma once
// Turns a fitted (or imported) sphere set into the control-point model the runtime loads:
// each arm's chain from the robot config, its spheres on the chain's frames, the other
// links' spheres as static body spheres, margins, controller parameters, metrics, the
// source hash, and the link pairs the controller never compares.
//
// Ignored pairs are generated the way MoveIt's Setup Assistant builds its collision
// matrix, on the spheres: "adjacent" (parent/child links, links joined by fixed joints
// counting as one body), "default" (touching at the home pose: every joint at 0, or the
// middle of its range when 0 is outside it; links on one branch of the tree only), "always" (touching in every one of N random
// poses), "never" (their influence spheres, r + margin, meeting in none of them: the
// stricter test, since a pair ignored for "never" is one the controller cannot protect) and
// "always_near" (influence spheres meeting in every pose, geometric spheres in none: a pair
// that would repel forever).
// Intra-arm pairs are listed too (the controller's intra_arm_pairs option uses them).
#include <string>
#include <vector>

#include "sphereguard/config/control_document.h"
#include "sphereguard/config/link_spheres.h"
#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/robot/robot_config.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::model {

struct BuildOptions {
  int pair_samples = 1000;   // random poses for "always" / "never"
  unsigned pair_seed = 1;    // the same seed gives the same pairs
  bool generate_ignored_pairs = true;
  // Further pairs to ignore (from another tool's config, or the user): every name is
  // checked against the URDF; unknown names are dropped with a warning (cuRobo's UR10e
  // config names a "forarm_link" that does not exist).
  std::vector<config::IgnoredPair> extra_ignored_pairs;
  bool hash_sources = true;  // hash the URDF and the meshes of the fitted geometry
  std::vector<std::string>* warnings = nullptr;  // receives one line per thing worth saying
};

// Throws sg::Error(Arm) when a config arm cannot be built as a chain and sg::Error(Urdf)
// when the sphere set names a link that is not in the URDF.
config::ControlDocument buildControlModel(const robot::RobotModel& robot, const robot::RobotConfig& config,
                                          const fit::SphereSet& spheres, const BuildOptions& options = {});

// Another tool's per-link sphere lists (config::readCuroboSpheres) as a sphere set.
fit::SphereSet sphereSetFromLinkSpheres(const std::vector<config::LinkSphereList>& links, const std::string& source,
                                        const std::string& method);

// The sphere set of another tool's file for `import`: "curobo" (collision_spheres) or "xrdf",
// whose ignored self-collision pairs join `build.extra_ignored_pairs`, or "urdf" (a
// spherized URDF). What the readers found worth saying goes to `warnings`.
fit::SphereSet readForeignSpheres(const std::string& format, const std::filesystem::path& file, BuildOptions& build,
                                  std::vector<std::string>& warnings);

// A robot config for a robot without one: the arms robot::proposeNamedArms finds and names.
robot::RobotConfig proposeRobotConfig(const robot::RobotModel& robot);

}  // namespace sg::model
