#include "sphereguard/geometry/hole_filling.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/utility.h>

namespace sg::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

uint64_t edgeKey(int a, int b) {
  const uint64_t lo = static_cast<uint64_t>(std::min(a, b)), hi = static_cast<uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

}  // namespace

HoleFilling fillHoles(const TriangleMesh& mesh, size_t max_loop_vertices) {
  HoleFilling out;
  out.mesh = mesh;
  // Uses of each undirected edge, with the direction of the first use.
  struct Use {
    int count = 0;
    int from = -1, to = -1;
  };
  std::unordered_map<uint64_t, Use> uses;
  uses.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      Use& use = uses[edgeKey(t[k], t[(k + 1) % 3])];
      if (use.count++ == 0) {
        use.from = t[k];
        use.to = t[(k + 1) % 3];
      }
    }
  // Boundary edges, as their face runs them: a patch has to run each the other way round.
  std::unordered_map<int, int> next;  // boundary vertex -> next vertex along its face's edge
  for (const auto& [key, use] : uses) {
    if (use.count > 2) {
      out.failure = "an edge is shared by more than two faces";
      return out;
    }
    if (use.count == 1 && !next.emplace(use.from, use.to).second) {
      out.failure = "a boundary vertex lies on more than one hole";
      return out;
    }
  }
  if (next.empty()) {
    out.failure = "no holes";
    return out;
  }
  // Start loops from the smallest vertex index, so the result does not depend on hash order.
  std::vector<int> starts;
  starts.reserve(next.size());
  for (const auto& entry : next) starts.push_back(entry.first);
  std::sort(starts.begin(), starts.end());
  std::unordered_map<int, bool> visited;
  for (int start : starts) {
    if (visited[start]) continue;
    std::vector<int> loop;
    for (int v = start;;) {
      if (visited[v]) {
        if (v != start) {
          out.failure = "a hole's boundary runs into another";
          return out;
        }
        break;
      }
      visited[v] = true;
      loop.push_back(v);
      auto it = next.find(v);
      if (it == next.end()) {
        out.failure = "a hole's boundary is not a closed loop";
        return out;
      }
      v = it->second;
      if (loop.size() > max_loop_vertices) {
        out.failure = "a hole has more than " + std::to_string(max_loop_vertices) + " boundary vertices";
        return out;
      }
    }
    if (loop.size() < 3) {
      out.failure = "a hole has fewer than three corners";
      return out;
    }
    std::vector<Kernel::Point_3> polyline;
    polyline.reserve(loop.size());
    for (int v : loop) polyline.emplace_back(mesh.vertices[v].x(), mesh.vertices[v].y(), mesh.vertices[v].z());
    std::vector<CGAL::Triple<int, int, int>> patch;
    patch.reserve(loop.size() - 2);
    CGAL::Polygon_mesh_processing::triangulate_hole_polyline(polyline, std::back_inserter(patch));
    if (patch.empty()) {
      out.failure = "a hole could not be triangulated (its boundary is degenerate)";
      return out;
    }
    // The patch runs its rim edges one way; the surface runs loop[i] -> loop[i+1], so the
    // patch must run them loop[i+1] -> loop[i]. Find the sense of the patch on one rim edge.
    bool reverse = false;
    for (const auto& t : patch) {
      const int c[3] = {t.first, t.second, t.third};
      for (int k = 0; k < 3; ++k) {
        const int a = c[k], b = c[(k + 1) % 3];
        if ((a + 1) % static_cast<int>(loop.size()) == b) reverse = true;  // runs loop[a] -> loop[a+1]
      }
    }
    for (const auto& t : patch) {
      Eigen::Vector3i face(loop[t.first], loop[t.second], loop[t.third]);
      if (reverse) std::swap(face[1], face[2]);
      const Eigen::Vector3d& a = mesh.vertices[face[0]];
      out.patch_area += 0.5 * (mesh.vertices[face[1]] - a).cross(mesh.vertices[face[2]] - a).norm();
      out.mesh.triangles.push_back(face);
    }
    ++out.holes;
  }
  return out;
}

}  // namespace sg::geometry
