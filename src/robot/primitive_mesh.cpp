#include "sphereguard/robot/primitive_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace sg::robot {

Mesh boxMesh(const Eigen::Vector3d& size) {
  Mesh mesh;
  const Eigen::Vector3d h = size / 2;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // Two triangles per face, counter-clockwise seen from outside.
  const int faces[6][4] = {
      {0, 2, 3, 1},  // z-
      {4, 5, 7, 6},  // z+
      {0, 1, 5, 4},  // y-
      {2, 6, 7, 3},  // y+
      {0, 4, 6, 2},  // x-
      {1, 3, 7, 5},  // x+
  };
  for (const auto& f : faces) {
    mesh.triangles.emplace_back(f[0], f[1], f[2]);
    mesh.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return mesh;
}

Mesh cylinderMesh(double radius, double length, int segments) {
  Mesh mesh;
  const int n = std::max(segments, 3);
  const double vertex_radius = radius / std::cos(std::numbers::pi / n);
  const double hz = length / 2;
  for (int ring = 0; ring < 2; ++ring) {
    const double z = ring == 0 ? -hz : hz;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      mesh.vertices.emplace_back(vertex_radius * std::cos(a), vertex_radius * std::sin(a), z);
    }
  }
  const int bottom_centre = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, -hz);
  const int top_centre = bottom_centre + 1;
  mesh.vertices.emplace_back(0, 0, hz);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    // side quad (i, j) bottom → top, normal pointing outward
    mesh.triangles.emplace_back(i, j, n + j);
    mesh.triangles.emplace_back(i, n + j, n + i);
    mesh.triangles.emplace_back(bottom_centre, j, i);  // bottom cap faces -z
    mesh.triangles.emplace_back(top_centre, n + i, n + j);  // top cap faces +z
  }
  return mesh;
}

Mesh sphereMesh(double radius, int subdivisions) {
  Mesh mesh;
  const double t = (1 + std::sqrt(5.0)) / 2;
  const double ico[12][3] = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                             {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& v : ico) mesh.vertices.push_back(Eigen::Vector3d(v[0], v[1], v[2]).normalized());
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoint_of_edge;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = midpoint_of_edge.try_emplace(key, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
      return it->second;
    };
    std::vector<Eigen::Vector3i> finer;
    finer.reserve(mesh.triangles.size() * 4);
    for (const auto& tri : mesh.triangles) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      finer.emplace_back(tri[0], a, c);
      finer.emplace_back(tri[1], b, a);
      finer.emplace_back(tri[2], c, b);
      finer.emplace_back(a, b, c);
    }
    mesh.triangles = std::move(finer);
  }
  // The vertices lie on the unit sphere, the faces inside it; push everything out until the
  // closest face plane touches the sphere of `radius` (the polyhedron is convex, so then it
  // contains the whole ball).
  double inscribed = 1.0;
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d normal = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a).normalized();
    inscribed = std::min(inscribed, std::abs(normal.dot(a)));
  }
  for (auto& v : mesh.vertices) v *= radius / inscribed;
  return mesh;
}

}  // namespace sg::robot
