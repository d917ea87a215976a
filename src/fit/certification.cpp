#include "sphereguard/fit/certification.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sphereguard/fit/coverage_samples.h"

namespace sg::fit {
namespace {

// Radii are grown a hair past the point they must reach, so that the covered point
// stays covered after the radius is printed and read back.
constexpr double kGrowthSlack = 1e-9;
constexpr int kMaxDepth = 64;

struct Piece {
  Eigen::Vector3d v[3];
  int depth = 0;
};

}  // namespace

GapBoundResult certifiedGapBound(const geometry::TriangleMesh& surface, const std::vector<Sphere>& spheres,
                                 double tolerance) {
  GapBoundResult result;
  if (spheres.empty()) {
    result.bound = std::numeric_limits<double>::infinity();
    return result;
  }
  const size_t k = spheres.size();
  // Branch and bound on the maximum: `floor` is the largest gap seen at a vertex (a true
  // gap, so the maximum is at least that); a piece whose upper bound cannot exceed it by
  // more than the tolerance need not be split further.
  double floor = 0;
  std::vector<double> gaps[3];
  for (auto& g : gaps) g.resize(k);
  std::vector<Piece> stack;
  for (const auto& t : surface.triangles) {
    stack.push_back({{surface.vertices[static_cast<size_t>(t[0])], surface.vertices[static_cast<size_t>(t[1])],
                      surface.vertices[static_cast<size_t>(t[2])]},
                     0});
    while (!stack.empty()) {
      const Piece piece = stack.back();
      stack.pop_back();
      ++result.pieces;
      for (int a = 0; a < 3; ++a)
        for (size_t i = 0; i < k; ++i) gaps[a][i] = (piece.v[a] - spheres[i].center).norm() - spheres[i].radius;
      bool covered = false;
      for (size_t i = 0; i < k && !covered; ++i) covered = gaps[0][i] <= 0 && gaps[1][i] <= 0 && gaps[2][i] <= 0;
      if (covered) continue;
      int longest = 0;
      double edge[3];
      for (int e = 0; e < 3; ++e) {
        edge[e] = (piece.v[(e + 1) % 3] - piece.v[e]).norm();
        if (edge[e] > edge[longest]) longest = e;
      }
      const double diameter = edge[longest];
      // Deepest vertex: every point of the piece is within `diameter` of it.
      double deepest = std::numeric_limits<double>::infinity();
      int deepest_vertex = 0, deepest_sphere = 0;
      for (int a = 0; a < 3; ++a)
        for (size_t i = 0; i < k; ++i)
          if (gaps[a][i] < deepest) {
            deepest = gaps[a][i];
            deepest_vertex = a;
            deepest_sphere = static_cast<int>(i);
          }
      if (deepest + diameter <= 0) continue;
      for (int a = 0; a < 3; ++a) {
        double g = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < k; ++i) g = std::min(g, gaps[a][i]);
        floor = std::max(floor, g);
      }
      if (diameter <= tolerance || piece.depth >= kMaxDepth || deepest + diameter <= floor + tolerance) {
        result.bound = std::max(result.bound, deepest + diameter);
        const double reach = (piece.v[deepest_vertex] - spheres[static_cast<size_t>(deepest_sphere)].center).norm();
        result.grow.emplace_back(deepest_sphere, reach + diameter);
        continue;
      }
      const Eigen::Vector3d mid = 0.5 * (piece.v[longest] + piece.v[(longest + 1) % 3]);
      Piece first = piece, second = piece;
      first.v[(longest + 1) % 3] = mid;
      second.v[longest] = mid;
      first.depth = second.depth = piece.depth + 1;
      stack.push_back(first);
      stack.push_back(second);
    }
  }
  return result;
}

CertificationReport certifyCoverage(const geometry::MeshShape& shape, std::vector<Sphere>& spheres,
                                    const CertificationOptions& options) {
  CertificationReport report;
  if (spheres.empty()) {
    report.certified_gap_bound = report.initial_gap_bound = std::numeric_limits<double>::infinity();
    return report;
  }
  std::vector<double> original;
  for (const auto& s : spheres) original.push_back(s.radius);

  // Each uncovered fresh sample grows the sphere it is nearest to reaching.
  for (const auto& p : coverageSamples(shape, options.samples, options.seed)) {
    int nearest = -1;
    const double gap = unionGap(p, spheres, nearest);
    if (gap <= 0) continue;
    ++report.uncovered_samples;
    spheres[static_cast<size_t>(nearest)].radius += gap + kGrowthSlack;
  }
  for (size_t i = 0; i < spheres.size(); ++i)
    report.sample_growth = std::max(report.sample_growth, spheres[i].radius - original[i]);

  for (int round = 0; round < options.max_rounds; ++round) {
    GapBoundResult bound = certifiedGapBound(shape.surface(), spheres, options.piece_tolerance);
    if (round == 0) report.initial_gap_bound = bound.bound;
    report.certified_gap_bound = bound.bound;
    report.pieces = bound.pieces;
    if (bound.grow.empty() || round + 1 == options.max_rounds) break;
    for (const auto& [index, radius] : bound.grow) {
      Sphere& s = spheres[static_cast<size_t>(index)];
      s.radius = std::max(s.radius, radius + kGrowthSlack);
    }
  }
  for (size_t i = 0; i < spheres.size(); ++i) report.growth = std::max(report.growth, spheres[i].radius - original[i]);
  return report;
}

}  // namespace sg::fit
