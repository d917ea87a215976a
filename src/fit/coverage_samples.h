#pragma once
// The points a sphere set must cover, and the gap of a point to a sphere union — shared by
// the optimizer, the certification and the metrics so that all three measure the same thing.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/geometry/mesh_shape.h"

namespace sg::fit {

// A surface sample is covered when its gap is at most this (DESIGN.md §2.2: 0.1 mm).
inline constexpr double kCoverageTolerance = 1e-4;

// Area-uniform samples of shape.surface(), plus every vertex and points along the sharp
// and boundary edges: rims are where a sphere union leaves gaps first, and area sampling
// reaches them last.
std::vector<Eigen::Vector3d> coverageSamples(const geometry::MeshShape& shape, size_t area_samples,
                                             uint64_t seed);

// A deterministic lattice on every triangle with at most `spacing` between neighbours:
// each vertex once, each edge split into pieces no longer than the spacing (its points
// once), and each triangle's interior in rows parallel to its longest edge. Unlike
// random samples it leaves no holes wider than the spacing, which is what a cover needs,
// and it has points on every edge: on a convex crease the edge lies farther from a
// sphere's center than the faces beside it, so that is where a tight union leaves gaps.
std::vector<Eigen::Vector3d> surfaceLattice(const geometry::TriangleMesh& surface, double spacing);

// min_i(‖p − c_i‖ − r_i): negative inside the union, +inf for an empty set.
double unionGap(const Eigen::Vector3d& p, const std::vector<Sphere>& spheres);
// Same, and the index of the sphere that attains it (-1 for an empty set).
double unionGap(const Eigen::Vector3d& p, const std::vector<Sphere>& spheres, int& nearest);

// A per-link seed that does not depend on the order or the thread the links are fitted in.
uint64_t linkSeed(uint64_t seed, const std::string& link);

}  // namespace sg::fit
