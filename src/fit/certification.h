#pragma once
// Coverage certification (DESIGN.md §2.2): after optimizing, check coverage on a fresh,
// denser, independently seeded sample set and grow radii just enough to cover it; then
// bound the worst gap over the whole surface without sampling, by subdividing every
// triangle until each piece is provably inside one sphere, and grow radii until that
// bound is zero.
#include <cstdint>
#include <vector>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/geometry/mesh_shape.h"
#include "sphereguard/geometry/triangle_mesh.h"

namespace sg::fit {

struct CertificationOptions {
  size_t samples = 10000;          // area-uniform samples of the fresh set (plus vertices and rims)
  uint64_t seed = 0x5eed;          // independent of the optimizer's
  double piece_tolerance = 1e-5;   // [m] subdivision stops at pieces of this diameter
  int max_rounds = 8;              // bound → grow → bound rounds
};

struct CertificationReport {
  double sample_growth = 0;        // [m] largest radius growth from the fresh samples
  double growth = 0;               // [m] largest total radius growth (samples + bound)
  size_t uncovered_samples = 0;    // fresh samples the optimized set missed
  double initial_gap_bound = 0;    // [m] certified bound before growing for it
  double certified_gap_bound = 0;  // [m] certified bound of the final set (0 = fully covered)
  size_t pieces = 0;               // triangle pieces examined in the last round
};

// Sample-free upper bound on max over the surface of max(0, min_i(‖x−c_i‖−r_i)).
// A piece is covered when one sphere holds its three vertices (balls are convex) or when
// a vertex is deeper inside the union than the piece is wide (the gap is 1-Lipschitz);
// pieces narrower than `tolerance` contribute min over vertices of gap + diameter.
// `grow`, when given, receives for each uncovered piece the sphere index and the radius
// that would hold the whole piece.
struct GapBoundResult {
  double bound = 0;
  size_t pieces = 0;
  std::vector<std::pair<int, double>> grow;
};
GapBoundResult certifiedGapBound(const geometry::TriangleMesh& surface, const std::vector<Sphere>& spheres,
                                 double tolerance);

// Grows `spheres` in place until the fresh samples are covered and the certified bound is 0.
CertificationReport certifyCoverage(const geometry::MeshShape& shape, std::vector<Sphere>& spheres,
                                    const CertificationOptions& options);

}  // namespace sg::fit
