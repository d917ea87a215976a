#include "sphereguard/robot/mesh_topology.h"

#include <array>
#include <cmath>
#include <map>
#include <unordered_map>
#include <utility>

namespace sg::robot {

namespace {

struct GridKeyHash {
  size_t operator()(const std::array<long long, 3>& k) const {
    size_t h = 1469598103934665603ull;
    for (long long v : k) h = (h ^ static_cast<size_t>(v)) * 1099511628211ull;
    return h;
  }
};

}  // namespace

double signedVolume(const Mesh& mesh) {
  double six_volume = 0;
  for (const auto& t : mesh.triangles)
    six_volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six_volume / 6.0;
}

MeshTopology analyzeTopology(const Mesh& mesh, double weld_tolerance) {
  MeshTopology topo;
  std::unordered_map<std::array<long long, 3>, int, GridKeyHash> id_of_cell;
  std::vector<int> welded(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const std::array<long long, 3> key{std::llround(v.x() / weld_tolerance), std::llround(v.y() / weld_tolerance),
                                       std::llround(v.z() / weld_tolerance)};
    welded[i] = id_of_cell.try_emplace(key, static_cast<int>(id_of_cell.size())).first->second;
  }
  topo.vertices = static_cast<int>(id_of_cell.size());

  // For every undirected edge: how often it is traversed a→b (a<b) and b→a.
  std::map<std::pair<int, int>, std::pair<int, int>> uses;
  for (const auto& t : mesh.triangles) {
    const int c[3] = {welded[t[0]], welded[t[1]], welded[t[2]]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
      ++topo.degenerate_triangles;
      continue;
    }
    ++topo.triangles;
    for (int e = 0; e < 3; ++e) {
      const int a = c[e], b = c[(e + 1) % 3];
      auto& use = uses[std::minmax(a, b)];
      (a < b ? use.first : use.second)++;
    }
  }
  for (const auto& [edge, use] : uses) {
    const int total = use.first + use.second;
    if (total == 1)
      ++topo.boundary_edges;
    else if (total > 2)
      ++topo.non_manifold_edges;
    else if (use.first != 1)
      ++topo.misoriented_edges;
  }
  topo.signed_volume = signedVolume(mesh);
  return topo;
}

}  // namespace sg::robot
