#pragma once
// A plain indexed triangle mesh (Eigen + std only): the geometry layer's input and output.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace sg::geometry {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, counter-clockwise seen from outside

  bool empty() const { return triangles.empty(); }
};

// Axis-aligned bounds of all vertices; an empty box when there are none.
Eigen::AlignedBox3d meshBounds(const TriangleMesh& mesh);
// Total triangle area.
double meshArea(const TriangleMesh& mesh);
// Signed volume by the divergence theorem: positive for a closed, outward-oriented mesh.
double meshSignedVolume(const TriangleMesh& mesh);
// Convex hull of a point set as an outward-oriented triangle mesh (CGAL::convex_hull_3).
// Returns an empty mesh when the points span no volume (fewer than 4, coplanar, collinear).
TriangleMesh convexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace sg::geometry
