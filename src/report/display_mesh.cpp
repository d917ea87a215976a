#include "sphereguard/report/display_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace sg::report {
namespace {

// One pass of vertex clustering at cell size `cell`: every vertex moves to the mean of its
// cell; triangles that lose an edge, or repeat another, are dropped.
robot::Mesh clusterVertices(const robot::Mesh& mesh, double cell) {
  const Eigen::Vector3d origin = mesh.bounds().min();
  std::map<std::array<long long, 3>, int> cell_index;
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  std::vector<int> remap(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d u = (mesh.vertices[i] - origin) / cell;
    const std::array<long long, 3> key{static_cast<long long>(std::floor(u.x())), static_cast<long long>(std::floor(u.y())),
                                       static_cast<long long>(std::floor(u.z()))};
    const auto [it, inserted] = cell_index.emplace(key, static_cast<int>(sums.size()));
    if (inserted) {
      sums.push_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    remap[i] = it->second;
    sums[it->second] += mesh.vertices[i];
    ++counts[it->second];
  }
  robot::Mesh out;
  out.vertices.reserve(sums.size());
  for (size_t c = 0; c < sums.size(); ++c) out.vertices.push_back(sums[c] / counts[c]);
  std::set<std::array<int, 3>> seen;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i m(remap[t[0]], remap[t[1]], remap[t[2]]);
    if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) continue;
    std::array<int, 3> key{m[0], m[1], m[2]};
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) continue;
    out.triangles.push_back(m);
  }
  return out;
}

}  // namespace

robot::Mesh decimateForDisplay(const robot::Mesh& mesh, size_t max_triangles) {
  if (mesh.triangles.size() <= max_triangles || mesh.vertices.empty()) return mesh;
  const double diagonal = mesh.bounds().diagonal().norm();
  if (!(diagonal > 0)) return mesh;
  // Start fine and coarsen by a quarter each pass: the first cell that meets the budget keeps
  // the most detail the budget allows, to within that factor.
  double cell = diagonal / 400.0;
  robot::Mesh out = clusterVertices(mesh, cell);
  while (out.triangles.size() > max_triangles && cell < diagonal) {
    cell *= 1.25;
    out = clusterVertices(mesh, cell);
  }
  // Drop vertices no triangle uses.
  std::vector<int> used(out.vertices.size(), -1);
  robot::Mesh compact;
  for (auto& t : out.triangles)
    for (int k = 0; k < 3; ++k) {
      if (used[t[k]] < 0) {
        used[t[k]] = static_cast<int>(compact.vertices.size());
        compact.vertices.push_back(out.vertices[t[k]]);
      }
      t[k] = used[t[k]];
    }
  compact.triangles = std::move(out.triangles);
  return compact;
}

}  // namespace sg::report
