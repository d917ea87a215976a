#include "sphereguard/fit/metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "sphereguard/fit/coverage_samples.h"

namespace sg::fit {
namespace {

// Points spread evenly over a unit sphere (Fibonacci lattice), turned by a seeded random
// rotation so that two evaluations with different seeds probe different points.
std::vector<Eigen::Vector3d> unitSpherePoints(size_t count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const Eigen::Quaterniond turn = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
  std::vector<Eigen::Vector3d> points;
  points.reserve(count);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (size_t i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(count);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * static_cast<double>(i);
    points.push_back(turn * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z));
  }
  return points;
}

}  // namespace

Metrics evaluate(const geometry::MeshShape& shape, const std::vector<Sphere>& spheres, uint64_t seed,
                 const EvaluationOptions& options) {
  Metrics m;
  m.n = static_cast<int>(spheres.size());
  m.geometry_volume = shape.volume();
  m.surface_area = shape.area();

  // Coverage and gaps on area-uniform samples only: each sample stands for the same area.
  const std::vector<Eigen::Vector3d> samples = shape.sampleSurface(options.surface_samples, seed);
  std::vector<double> gaps;
  gaps.reserve(samples.size());
  size_t covered = 0;
  for (const auto& p : samples) {
    const double gap = unionGap(p, spheres);
    if (gap <= kCoverageTolerance) ++covered;
    gaps.push_back(std::max(0.0, gap));
  }
  if (!gaps.empty()) {
    m.surface_coverage = static_cast<double>(covered) / static_cast<double>(gaps.size());
    m.gap_max = *std::max_element(gaps.begin(), gaps.end());
    const size_t rank = std::min(gaps.size() - 1, static_cast<size_t>(std::ceil(0.95 * gaps.size())) - 1);
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(rank), gaps.end());
    m.gap_p95 = gaps[rank];
  }
  if (spheres.empty()) return m;

  std::vector<Eigen::Vector3d> centers;
  std::vector<double> radii;
  for (const auto& s : spheres) {
    centers.push_back(s.center);
    radii.push_back(s.radius);
  }
  const geometry::UnionVolume volumes =
      geometry::sphereUnionVolume(shape, centers, radii, options.volume_samples, seed ^ 0xA5A5A5A5ull);
  m.union_volume = volumes.union_volume;
  m.excess_volume = volumes.outside_volume;
  if (m.geometry_volume > 0) {
    m.volume_ratio = m.union_volume / m.geometry_volume;
    m.excess_ratio = m.excess_volume / m.geometry_volume;
  }

  // Protrusion: points of the union's boundary (on one sphere, inside no other) that lie
  // outside the solid; the farthest one from the solid. Points are spread over the spheres
  // in proportion to their areas.
  double area_sum = 0;
  for (const auto& s : spheres) area_sum += s.radius * s.radius;
  const std::vector<Eigen::Vector3d> unit = unitSpherePoints(std::max<size_t>(options.protrusion_samples, 64), seed + 17);
  std::vector<Eigen::Vector3d> boundary;
  for (size_t i = 0; i < spheres.size(); ++i) {
    const double share = area_sum > 0 ? spheres[i].radius * spheres[i].radius / area_sum : 0;
    const size_t count = std::max<size_t>(32, static_cast<size_t>(share * static_cast<double>(unit.size())));
    const size_t stride = std::max<size_t>(1, unit.size() / count);
    for (size_t u = i % stride; u < unit.size(); u += stride) {
      const Eigen::Vector3d p = spheres[i].center + spheres[i].radius * unit[u];
      bool hidden = false;
      for (size_t j = 0; j < spheres.size() && !hidden; ++j)
        hidden = j != i && (p - spheres[j].center).norm() < spheres[j].radius;
      if (!hidden) boundary.push_back(p);
    }
  }
  const std::vector<uint8_t> inside = geometry::insideMany(shape, boundary);
  for (size_t b = 0; b < boundary.size(); ++b)
    if (!inside[b]) m.protrusion_max = std::max(m.protrusion_max, shape.signedDistance(boundary[b]));
  return m;
}

Metrics totalMetrics(const std::vector<LinkSpheres>& links) {
  Metrics t;
  double covered_area = 0;
  for (const auto& link : links) {
    const Metrics& m = link.metrics;
    t.n += m.n;
    t.fit_seconds += m.fit_seconds;
    t.geometry_volume += m.geometry_volume;
    t.union_volume += m.union_volume;
    t.excess_volume += m.excess_volume;
    t.surface_area += m.surface_area;
    covered_area += m.surface_coverage * m.surface_area;
    t.gap_max = std::max(t.gap_max, m.gap_max);
    t.gap_p95 = std::max(t.gap_p95, m.gap_p95);
    t.protrusion_max = std::max(t.protrusion_max, m.protrusion_max);
    t.certified_gap_bound = std::max(t.certified_gap_bound, m.certified_gap_bound);
    t.certification_growth = std::max(t.certification_growth, m.certification_growth);
  }
  if (t.surface_area > 0) t.surface_coverage = covered_area / t.surface_area;
  if (t.geometry_volume > 0) {
    t.volume_ratio = t.union_volume / t.geometry_volume;
    t.excess_ratio = t.excess_volume / t.geometry_volume;
  }
  return t;
}

}  // namespace sg::fit
