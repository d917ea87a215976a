#pragma once
// The quality metrics of DESIGN.md §2.2, computed the same way for our sphere sets and for
// other tools', on samples independent of any optimizer's.
#include <cstdint>
#include <vector>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/geometry/mesh_shape.h"

namespace sg::fit {

struct EvaluationOptions {
  size_t surface_samples = 20000;        // area-uniform samples for coverage and gaps
  size_t volume_samples = 200000;        // stratified points for the union's volumes
  size_t protrusion_samples = 4000;      // points on the spheres' surfaces, spread over the spheres
};

// Fills every field of Metrics but fit_seconds, certified_gap_bound and certification_growth
// (which belong to the fit, not to the set).
Metrics evaluate(const geometry::MeshShape& shape, const std::vector<Sphere>& spheres, uint64_t seed,
                 const EvaluationOptions& options = {});

// The robot's row: volumes and areas summed, ratios from the sums, coverage weighted by
// area, worst cases (gaps, protrusion, bound, growth) as maxima, counts and times summed.
Metrics totalMetrics(const std::vector<LinkSpheres>& links);

}  // namespace sg::fit
