#include "mesh_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>

namespace sg::test {
namespace {

using Box = Eigen::AlignedBox3d;

Box triangleBox(const TriMesh& m, const std::array<int, 3>& t) {
  Box box;
  for (int i : t) box.extend(m.vertices[i]);
  return box;
}

// Segment pq against triangle abc, strictly inside both (a touch at a shared vertex or edge
// of the tessellation is not a crossing).
bool segmentCrossesTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double eps = 1e-9;
  const Eigen::Vector3d d = q - p, e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-18) return false;  // parallel
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  if (u <= eps || u >= 1 - eps) return false;
  const Eigen::Vector3d qv = s.cross(e1);
  const double v = d.dot(qv) / det;
  if (v <= eps || u + v >= 1 - eps) return false;
  const double t = e2.dot(qv) / det;
  return t > eps && t < 1 - eps;
}

// Ray parity: is `point` inside the closed mesh? The odd direction avoids hitting edges.
bool inside(const TriMesh& mesh, const Eigen::Vector3d& point) {
  const Eigen::Vector3d far = point + 100.0 * Eigen::Vector3d(0.3127, 0.5619, 0.7661).normalized();
  int crossings = 0;
  for (const auto& t : mesh.triangles)
    if (segmentCrossesTriangle(point, far, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])) ++crossings;
  return crossings % 2 == 1;
}

Box meshBox(const TriMesh& m) {
  Box box;
  for (const auto& v : m.vertices) box.extend(v);
  return box;
}

// Edges of `edges_of` cross triangles of `triangles_of`, both restricted to `region`.
bool anyEdgeCrosses(const TriMesh& edges_of, const TriMesh& triangles_of, const Box& region) {
  std::vector<int> candidates;
  std::vector<Box> boxes;
  for (int i = 0; i < static_cast<int>(triangles_of.triangles.size()); ++i) {
    Box box = triangleBox(triangles_of, triangles_of.triangles[i]);
    if (box.intersects(region)) candidates.push_back(i), boxes.push_back(box);
  }
  if (candidates.empty()) return false;
  for (const auto& t : edges_of.triangles) {
    if (!triangleBox(edges_of, t).intersects(region)) continue;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = edges_of.vertices[t[k]];
      const Eigen::Vector3d& q = edges_of.vertices[t[(k + 1) % 3]];
      Box edge_box;
      edge_box.extend(p);
      edge_box.extend(q);
      for (size_t c = 0; c < candidates.size(); ++c) {
        if (!boxes[c].intersects(edge_box)) continue;
        const auto& tri = triangles_of.triangles[candidates[c]];
        if (segmentCrossesTriangle(p, q, triangles_of.vertices[tri[0]], triangles_of.vertices[tri[1]],
                                   triangles_of.vertices[tri[2]]))
          return true;
      }
    }
  }
  return false;
}


Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  // Voronoi regions of the triangle (Ericson, Real-Time Collision Detection, 5.1.5).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double segmentSegmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                              const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r), c = d1.dot(r), b = d1.dot(d2);
  const double denom = a * e - b * b;
  double s = denom > 1e-20 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0) t = 0, s = std::clamp(-c / a, 0.0, 1.0);
  else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

double boxDistance(const Box& a, const Box& b) {
  return (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0).norm();
}

double triangleDistance(const TriMesh& ma, const std::array<int, 3>& ta, const TriMesh& mb, const std::array<int, 3>& tb) {
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& p = ma.vertices[ta[k]];
    best = std::min(best, (p - closestPointOnTriangle(p, mb.vertices[tb[0]], mb.vertices[tb[1]], mb.vertices[tb[2]])).norm());
    const Eigen::Vector3d& q = mb.vertices[tb[k]];
    best = std::min(best, (q - closestPointOnTriangle(q, ma.vertices[ta[0]], ma.vertices[ta[1]], ma.vertices[ta[2]])).norm());
    for (int l = 0; l < 3; ++l)
      best = std::min(best, segmentSegmentDistance(ma.vertices[ta[k]], ma.vertices[ta[(k + 1) % 3]], mb.vertices[tb[l]],
                                                   mb.vertices[tb[(l + 1) % 3]]));
  }
  return best;
}

}  // namespace

TriMesh readBinaryStl(const std::string& bytes) {
  TriMesh mesh;
  if (bytes.size() < 84) {
    ADD_FAILURE() << "STL shorter than its header";
    return mesh;
  }
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  if (bytes.size() != 84 + 50ull * count) {
    ADD_FAILURE() << "STL size " << bytes.size() << " does not match " << count << " triangles";
    return mesh;
  }
  std::map<std::array<float, 3>, int> index;
  for (uint32_t i = 0; i < count; ++i) {
    const char* facet = bytes.data() + 84 + 50ull * i;
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      std::array<float, 3> xyz{};
      std::memcpy(xyz.data(), facet + 12 + 12 * k, 12);
      auto [it, inserted] = index.emplace(xyz, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
      tri[k] = it->second;
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

Topology topology(const TriMesh& mesh) {
  Topology topo;
  std::map<std::pair<int, int>, int> directed;  // directed edge -> count
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm() < 1e-14)
      ++topo.degenerate_triangles;
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (edge.first > edge.second && directed.count({edge.second, edge.first})) continue;  // counted with its twin
    ++topo.edges;
    const auto twin = directed.find({edge.second, edge.first});
    const int reverse = twin == directed.end() ? 0 : twin->second;
    if (count + reverse != 2) ++topo.edges_not_shared_by_two;
    else if (count != 1) ++topo.edges_same_direction;
  }
  // Around each vertex the opposite edges (b -> c of each triangle (v, b, c)) must chain
  // into one closed loop: a disc neighbourhood, not two cones touching at a point.
  std::vector<std::map<int, int>> next(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) next[t[k]][t[(k + 1) % 3]] = t[(k + 2) % 3];
  std::vector<int> fan_size(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++fan_size[t[k]];
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (next[v].empty()) continue;
    const int start = next[v].begin()->first;
    int current = start, steps = 0;
    do {
      auto it = next[v].find(current);
      if (it == next[v].end()) break;
      current = it->second;
      ++steps;
    } while (current != start && steps <= fan_size[v]);
    if (current != start || steps != fan_size[v]) ++topo.vertices_not_a_single_fan;
  }
  return topo;
}

double signedVolume(const TriMesh& mesh) {
  double volume = 0;
  for (const auto& t : mesh.triangles)
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  return volume;
}

double longestEdge(const TriMesh& mesh) {
  double longest = 0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, (mesh.vertices[t[k]] - mesh.vertices[t[(k + 1) % 3]]).norm());
  return longest;
}

int selfIntersections(const TriMesh& mesh) {
  std::vector<Box> boxes;
  for (const auto& t : mesh.triangles) boxes.push_back(triangleBox(mesh, t));
  int crossings = 0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int p = t[k], q = t[(k + 1) % 3];
      if (p > q) continue;  // each undirected edge once
      Box edge_box;
      edge_box.extend(mesh.vertices[p]);
      edge_box.extend(mesh.vertices[q]);
      for (size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto& other = mesh.triangles[i];
        if (std::find(other.begin(), other.end(), p) != other.end() ||
            std::find(other.begin(), other.end(), q) != other.end() || !boxes[i].intersects(edge_box))
          continue;
        if (segmentCrossesTriangle(mesh.vertices[p], mesh.vertices[q], mesh.vertices[other[0]], mesh.vertices[other[1]],
                                   mesh.vertices[other[2]]))
          ++crossings;
      }
    }
  return crossings;
}

bool meshesIntersect(const TriMesh& a, const TriMesh& b) {
  const Box box_a = meshBox(a), box_b = meshBox(b);
  if (!box_a.intersects(box_b)) return false;
  const Box region = box_a.intersection(box_b);
  if (anyEdgeCrosses(a, b, region) || anyEdgeCrosses(b, a, region)) return true;
  // No crossing: they overlap only if one lies wholly inside the other.
  return inside(b, a.vertices.front()) || inside(a, b.vertices.front());
}

double surfaceDistance(const TriMesh& a, const TriMesh& b) {
  double best = 1e300;  // upper bound first: the closest pair of vertices
  for (const auto& p : a.vertices)
    for (const auto& q : b.vertices) best = std::min(best, (p - q).squaredNorm());
  best = std::sqrt(best);
  const Box box_a = meshBox(a), box_b = meshBox(b);
  std::vector<std::pair<int, Box>> near_a, near_b;
  for (int i = 0; i < static_cast<int>(a.triangles.size()); ++i) {
    const Box box = triangleBox(a, a.triangles[i]);
    if (boxDistance(box, box_b) <= best) near_a.emplace_back(i, box);
  }
  for (int i = 0; i < static_cast<int>(b.triangles.size()); ++i) {
    const Box box = triangleBox(b, b.triangles[i]);
    if (boxDistance(box, box_a) <= best) near_b.emplace_back(i, box);
  }
  for (const auto& [i, box_i] : near_a)
    for (const auto& [j, box_j] : near_b)
      if (boxDistance(box_i, box_j) < best) best = std::min(best, triangleDistance(a, a.triangles[i], b, b.triangles[j]));
  return best;
}

TriMesh transformed(const TriMesh& mesh, const Eigen::Isometry3d& transform) {
  TriMesh out = mesh;
  for (auto& v : out.vertices) v = transform * v;
  return out;
}

}  // namespace sg::test
