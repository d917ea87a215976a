#include "sphereguard/report/link_findings.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sg::report {
namespace {

// Evenly spread directions (Fibonacci lattice): no clusters at the poles, no randomness.
std::vector<Eigen::Vector3d> fibonacciDirections(int count, double twist) {
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(count);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < count; ++k) {
    const double z = 1.0 - (k + 0.5) * 2.0 / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = k * golden + twist;
    dirs.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return dirs;
}

}  // namespace

LinkFindings findLinkFindings(const geometry::MeshShape& shape, const std::vector<fit::Sphere>& spheres,
                              size_t surface_samples, int points_per_sphere, uint64_t seed) {
  LinkFindings findings;
  if (spheres.empty()) return findings;

  for (const Eigen::Vector3d& s : shape.sampleSurface(surface_samples, seed)) {
    double gap = std::numeric_limits<double>::infinity();
    for (const auto& sphere : spheres) gap = std::min(gap, (s - sphere.center).norm() - sphere.radius);
    if (gap > findings.worst_gap) {
      findings.worst_gap = gap;
      findings.worst_gap_point = s;
    }
  }

  findings.sphere_protrusion.assign(spheres.size(), 0.0);
  const auto dirs = fibonacciDirections(points_per_sphere, static_cast<double>(seed % 97) * 0.01);
  for (size_t i = 0; i < spheres.size(); ++i) {
    for (const auto& d : dirs) {
      const Eigen::Vector3d p = spheres[i].center + spheres[i].radius * d;
      // Only points on the union's boundary count: a cap hidden inside another sphere
      // does not stick out.
      bool buried = false;
      for (size_t j = 0; j < spheres.size() && !buried; ++j)
        buried = j != i && (p - spheres[j].center).norm() < spheres[j].radius - 1e-9;
      if (buried) continue;
      const double sd = shape.signedDistance(p);
      findings.sphere_protrusion[i] = std::max(findings.sphere_protrusion[i], sd);
      if (sd > findings.protrusion) {
        findings.protrusion = sd;
        findings.protrusion_point = p;
        findings.most_protruding = static_cast<int>(i);
      }
    }
  }
  if (findings.most_protruding >= 0) findings.protrusion_foot = shape.closestPoint(findings.protrusion_point);
  return findings;
}

}  // namespace sg::report
