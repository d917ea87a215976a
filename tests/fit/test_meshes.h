#pragma once
// Small closed, outward-oriented meshes with known geometry for the fit tests.
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "sphereguard/geometry/triangle_mesh.h"

namespace sg::test {

// Axis-aligned box centered at the origin with half sizes h.
inline geometry::TriangleMesh boxMesh(const Eigen::Vector3d& h) {
  geometry::TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) m.triangles.emplace_back(f[0], f[1], f[2]);
  return m;
}

// A closed surface of revolution about z: a pole at each end and, between them, rings
// given as (radius, z) from north to south.
inline geometry::TriangleMesh revolvedMesh(double north, const std::vector<std::pair<double, double>>& rings, double south,
                                           int segments) {
  geometry::TriangleMesh m;
  m.vertices.emplace_back(0, 0, north);
  for (const auto& [radius, z] : rings)
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * std::numbers::pi * j / segments;
      m.vertices.emplace_back(radius * std::cos(phi), radius * std::sin(phi), z);
    }
  m.vertices.emplace_back(0, 0, south);
  const int last = static_cast<int>(m.vertices.size()) - 1;
  const int count = static_cast<int>(rings.size());
  auto ring = [&](int i, int j) { return 1 + i * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) m.triangles.emplace_back(0, ring(0, j), ring(0, j + 1));
  for (int i = 0; i + 1 < count; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.emplace_back(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
      m.triangles.emplace_back(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    }
  for (int j = 0; j < segments; ++j) m.triangles.emplace_back(last, ring(count - 1, j + 1), ring(count - 1, j));
  return m;
}

// UV sphere of radius r (every vertex on the sphere).
inline geometry::TriangleMesh sphereMesh(double r, int rings = 24, int segments = 48) {
  std::vector<std::pair<double, double>> profile;
  for (int i = 1; i < rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    profile.emplace_back(r * std::sin(theta), r * std::cos(theta));
  }
  return revolvedMesh(r, profile, -r, segments);
}

// Closed cylinder of radius r along z from -length/2 to length/2 (rim vertices at radius r).
inline geometry::TriangleMesh cylinderMesh(double r, double length, int segments = 48) {
  geometry::TriangleMesh m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * std::numbers::pi * j / segments;
      m.vertices.emplace_back(r * std::cos(phi), r * std::sin(phi), k == 0 ? -length / 2 : length / 2);
    }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -length / 2);
  const int top = bottom + 1;
  m.vertices.emplace_back(0, 0, length / 2);
  for (int j = 0; j < segments; ++j) {
    const int a = j, b = (j + 1) % segments, c = segments + j, d = segments + (j + 1) % segments;
    m.triangles.emplace_back(a, b, d);
    m.triangles.emplace_back(a, d, c);
    m.triangles.emplace_back(bottom, b, a);
    m.triangles.emplace_back(top, c, d);
  }
  return m;
}

// Capsule: a cylinder of radius r along z from -length/2 to length/2 with hemispherical caps
// (every vertex on the capsule's surface; the two equators bound the cylinder).
inline geometry::TriangleMesh capsuleMesh(double r, double length, int cap_rings = 12, int segments = 48) {
  std::vector<std::pair<double, double>> profile;
  for (int i = 1; i <= cap_rings; ++i) {
    const double theta = 0.5 * std::numbers::pi * i / cap_rings;
    profile.emplace_back(r * std::sin(theta), length / 2 + r * std::cos(theta));
  }
  for (int i = 0; i < cap_rings; ++i) {
    const double theta = 0.5 * std::numbers::pi * (1.0 + static_cast<double>(i) / cap_rings);
    profile.emplace_back(r * std::sin(theta), -length / 2 + r * std::cos(theta));
  }
  return revolvedMesh(length / 2 + r, profile, -length / 2 - r, segments);
}

}  // namespace sg::test
