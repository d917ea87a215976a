#include "sphereguard/fit/coverage_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

namespace sg::fit {
namespace {

// Edges whose faces meet at more than this angle count as sharp.
constexpr double kSharpDihedralCos = 0.94;  // ~20°

}  // namespace

std::vector<Eigen::Vector3d> coverageSamples(const geometry::MeshShape& shape, size_t area_samples,
                                             uint64_t seed) {
  const auto& surface = shape.surface();
  std::vector<Eigen::Vector3d> samples = shape.sampleSurface(area_samples, seed);
  samples.insert(samples.end(), surface.vertices.begin(), surface.vertices.end());

  // Edge → the faces that use it, to find rims (sharp) and holes (one face).
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (size_t f = 0; f < surface.triangles.size(); ++f) {
    const Eigen::Vector3i& t = surface.triangles[f];
    for (int e = 0; e < 3; ++e) {
      int a = t[e], b = t[(e + 1) % 3];
      if (a > b) std::swap(a, b);
      edge_faces[{a, b}].push_back(static_cast<int>(f));
    }
  }
  auto faceNormal = [&](int f) {
    const Eigen::Vector3i& t = surface.triangles[static_cast<size_t>(f)];
    const Eigen::Vector3d n = (surface.vertices[t[1]] - surface.vertices[t[0]])
                                  .cross(surface.vertices[t[2]] - surface.vertices[t[0]]);
    const double len = n.norm();
    return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  };
  const double spacing = std::sqrt(std::max(shape.area(), 1e-12) / std::max<size_t>(area_samples, 1));
  for (const auto& [edge, faces] : edge_faces) {
    bool sharp = faces.size() != 2;
    if (!sharp) sharp = faceNormal(faces[0]).dot(faceNormal(faces[1])) < kSharpDihedralCos;
    if (!sharp) continue;
    const Eigen::Vector3d& a = surface.vertices[static_cast<size_t>(edge.first)];
    const Eigen::Vector3d& b = surface.vertices[static_cast<size_t>(edge.second)];
    const int pieces = static_cast<int>(std::ceil((b - a).norm() / spacing));
    for (int i = 1; i < pieces; ++i) samples.push_back(a + (b - a) * (static_cast<double>(i) / pieces));
  }
  return samples;
}

std::vector<Eigen::Vector3d> surfaceLattice(const geometry::TriangleMesh& surface, double spacing) {
  std::vector<Eigen::Vector3d> points = surface.vertices;
  if (!(spacing > 0)) return points;
  std::set<std::pair<int, int>> edges;
  for (const auto& t : surface.triangles)
    for (int e = 0; e < 3; ++e) edges.emplace(std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3]));
  for (const auto& edge : edges) {
    const Eigen::Vector3d& a = surface.vertices[static_cast<size_t>(edge.first)];
    const Eigen::Vector3d& b = surface.vertices[static_cast<size_t>(edge.second)];
    const int pieces = static_cast<int>(std::ceil((b - a).norm() / spacing));
    for (int i = 1; i < pieces; ++i) points.push_back(a + (b - a) * (static_cast<double>(i) / pieces));
  }
  // Interior: rows parallel to the longest edge, at most `spacing` apart, each split into
  // pieces no longer than the spacing (a sliver gets few rows, not a square grid).
  for (const auto& t : surface.triangles) {
    int base = 0;
    double longest = 0;
    for (int e = 0; e < 3; ++e) {
      const double len = (surface.vertices[static_cast<size_t>(t[(e + 1) % 3])] - surface.vertices[static_cast<size_t>(t[e])]).norm();
      if (len > longest) {
        longest = len;
        base = e;
      }
    }
    const Eigen::Vector3d& a = surface.vertices[static_cast<size_t>(t[base])];
    const Eigen::Vector3d& b = surface.vertices[static_cast<size_t>(t[(base + 1) % 3])];
    const Eigen::Vector3d& c = surface.vertices[static_cast<size_t>(t[(base + 2) % 3])];
    if (!(longest > 0)) continue;
    const double height = (b - a).cross(c - a).norm() / longest;
    const int rows = static_cast<int>(std::ceil(height / spacing));
    for (int row = 1; row < rows; ++row) {
      const double h = static_cast<double>(row) / rows;
      const Eigen::Vector3d p = a + h * (c - a), q = b + h * (c - b);
      const int pieces = static_cast<int>(std::ceil((q - p).norm() / spacing));
      for (int i = 1; i < pieces; ++i) points.push_back(p + (q - p) * (static_cast<double>(i) / pieces));
    }
  }
  return points;
}

double unionGap(const Eigen::Vector3d& p, const std::vector<Sphere>& spheres, int& nearest) {
  double best = std::numeric_limits<double>::infinity();
  nearest = -1;
  for (size_t i = 0; i < spheres.size(); ++i) {
    const double gap = (p - spheres[i].center).norm() - spheres[i].radius;
    if (gap < best) {
      best = gap;
      nearest = static_cast<int>(i);
    }
  }
  return best;
}

double unionGap(const Eigen::Vector3d& p, const std::vector<Sphere>& spheres) {
  int nearest = -1;
  return unionGap(p, spheres, nearest);
}

uint64_t linkSeed(uint64_t seed, const std::string& link) {
  // FNV-1a over the name, mixed with the seed (splitmix64 finalizer).
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : link) h = (h ^ c) * 1099511628211ull;
  uint64_t z = h + seed * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace sg::fit
