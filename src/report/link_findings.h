#pragma once
// What the link figure points at: where the spheres leave the link's surface uncovered
// (the worst surface sample) and which sphere sticks out of the geometry farthest.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/geometry/mesh_shape.h"

namespace sg::report {

struct LinkFindings {
  // Worst uncovered surface sample: max over samples s of min_i(‖s − c_i‖ − r_i).
  double worst_gap = 0;                              // [m], 0 when every sample is covered
  Eigen::Vector3d worst_gap_point = Eigen::Vector3d::Zero();
  bool uncovered() const { return worst_gap > kCoverageTolerance; }

  // The sphere whose cap reaches farthest outside the geometry (on the union's boundary).
  int most_protruding = -1;                          // sphere index, −1 when none sticks out
  double protrusion = 0;                             // [m] distance of that cap point to the surface
  Eigen::Vector3d protrusion_point = Eigen::Vector3d::Zero();   // on the sphere, outside the geometry
  Eigen::Vector3d protrusion_foot = Eigen::Vector3d::Zero();    // nearest surface point
  // Per sphere: how far its uncovered cap reaches outside the geometry [m] (0: inside).
  std::vector<double> sphere_protrusion;

  static constexpr double kCoverageTolerance = 1e-4;  // 0.1 mm, as surface_coverage counts it
};

// Samples `surface_samples` area-uniform points on the surface and `points_per_sphere`
// points on each sphere (deterministic for `seed`).
LinkFindings findLinkFindings(const geometry::MeshShape& shape, const std::vector<fit::Sphere>& spheres,
                              size_t surface_samples = 20000, int points_per_sphere = 400, uint64_t seed = 7);

}  // namespace sg::report
