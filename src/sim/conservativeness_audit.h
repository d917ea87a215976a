#pragma once
// Is the sphere model conservative against the real meshes? Over random configurations
// of both arms, the sphere model's gap (min over left×right sphere pairs of
// ‖p_i−p_j‖−r_i−r_j) must never exceed the true mesh distance: otherwise the spheres
// would report clearance the robot does not have.
#include <cstdint>
#include <limits>
#include <string>

#include "sphereguard/config/control_model.h"
#include "sphereguard/sim/mesh_ground_truth.h"

namespace sg::sim {

struct AuditOptions {
  int configurations = 10000;
  uint64_t seed = 1;
  int threads = 2;
  double tolerance = 1e-4;   // [m] gap − distance above this is a violation (0.1 mm, as coverage)
  double near = 0.05;        // [m] configurations with true distance below this are "near"
  // Every second configuration starts uniform, then a random left sphere and a random right
  // one are pulled toward each other for at most this many small steps, until their gap is below a random
  // goal in [-1, 6] cm: concentrates the audit where the arms are near (0: all uniform).
  // It only decides where to look; the check itself is the same.
  int near_bias_steps = 60;
};

struct AuditResult {
  int configurations = 0;
  double near = 0.05;
  int near_configurations = 0;      // true distance < near
  int collisions = 0;               // true distance <= 0
  int sphere_contacts = 0;          // sphere gap <= 0
  int violations = 0;               // gap − distance > tolerance
  int near_violations = 0;
  double worst_excess = -std::numeric_limits<double>::infinity();       // max(gap − distance), all
  double worst_near_excess = -std::numeric_limits<double>::infinity();  // max over near configurations
  double worst_distance = 0;        // true distance of the worst configuration
  double worst_gap = 0;
  int worst_index = -1;
  double seconds = 0;
};

// Configurations: each joint uniform in its limits ([-π, π] for continuous joints), half of
// them pulled near (see near_bias_steps), from a seeded generator per configuration index
// (independent of the thread count).
AuditResult auditConservativeness(const config::ControlModel& model, const MeshGroundTruth& truth,
                                  const AuditOptions& options);

std::string formatAudit(const AuditResult& result);

}  // namespace sg::sim
