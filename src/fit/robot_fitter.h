#pragma once
// Fits a whole robot: which links, how many spheres each (per arm, per link, in total or by
// tolerance), the fits on a thread pool, mirroring, certification and metrics.
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sphereguard/fit/certification.h"
#include "sphereguard/fit/link_fitter.h"
#include "sphereguard/fit/metrics.h"
#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/robot/robot_model.h"

namespace sg::fit {

enum class SphereBudget { PerArm, PerLink, Total, Tolerance };

struct ArmLinks {
  std::string name;
  std::vector<std::string> links;  // moving bodies, base to tip
};

struct RobotFitOptions {
  FitMethod method = FitMethod::Optimized;
  SphereBudget budget = SphereBudget::PerArm;
  int count = 10;                 // spheres per arm (the body links share as many) / per link / in total
  double tolerance = 0.3;         // excess ratio, for SphereBudget::Tolerance
  int max_spheres_per_link = 32;  // the tolerance search stops here
  std::map<std::string, int> link_spheres;  // per-link overrides (moving-body names)
  robot::GeometryKind geometry = robot::GeometryKind::Collision;
  uint64_t seed = 1;
  int threads = 0;                // 0: hardware concurrency
  bool mirror = false;            // fit arms[0] and mirror it onto arms[1] when they are mirror images
  bool share_copies = true;       // a body that is another's mesh moved takes its fit (same count); false: fit v1
  double mirror_tolerance = 2e-3; // [m] largest residual accepted for mirroring
  std::vector<ArmLinks> arms;
  std::vector<std::string> body_links;  // fitted links outside the arms
  LinkFitOptions link;            // samples and optimizer (seed is set per link)
  CertificationOptions certification;
  EvaluationOptions evaluation;
};

// The moving bodies of a chain from base to tip (the base link itself excluded: it belongs
// to the body the arm is mounted on).
std::vector<std::string> armBodies(const robot::RobotModel& model, const std::string& base, const std::string& tip);

using LinkProgress = std::function<void(const LinkSpheres&)>;

// Links without geometry are skipped and named in the result's note. Throws
// sg::Error(Geometry) naming the URDF and link when a link's geometry is there but unusable
// (flat, encloses no volume), or when no link has geometry at all. `progress` is called
// (serialized) as each link finishes.
SphereSet fitRobot(const robot::RobotModel& model, const RobotFitOptions& options, const LinkProgress& progress = {});

// The moving bodies outside `arm_bodies` that have `kind` geometry elements (loaded or not:
// a broken one must be reported, not skipped), in tree order: what is fitted as body links.
std::vector<std::string> bodiesOutsideArms(const robot::RobotModel& model, const std::set<std::string>& arm_bodies,
                                           robot::GeometryKind kind);

// The link's geometry as a MeshShape (rigidBodyMesh of the moving body).
geometry::MeshShape linkShape(const robot::RobotModel& model, const std::string& link, robot::GeometryKind kind);

// Metrics of another set, link by link, on this robot's geometry, with the same evaluate().
// Links of `set` that are not moving bodies are mapped onto their moving ancestor.
SphereSet evaluateSphereSet(const robot::RobotModel& model, const SphereSet& set, robot::GeometryKind kind,
                            uint64_t seed, const EvaluationOptions& options = {}, int threads = 0);


}  // namespace sg::fit
