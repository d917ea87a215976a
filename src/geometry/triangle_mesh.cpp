#include "geometry/triangle_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <unordered_map>

namespace sg::geometry {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Hull = CGAL::Surface_mesh<Point>;
}  // namespace

Eigen::AlignedBox3d meshBounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;  // default-constructed box is empty
  for (const auto& v : mesh.vertices) box.extend(v);
  return box;
}

double meshArea(const TriangleMesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    area += 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
  }
  return area;
}

double meshSignedVolume(const TriangleMesh& mesh) {
  // Tetrahedra against a point near the mesh rather than the origin: same result for a closed
  // mesh, far less cancellation for meshes placed far from the origin.
  const Eigen::Vector3d reference = mesh.vertices.empty() ? Eigen::Vector3d::Zero() : mesh.vertices.front();
  double six_volume = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - reference;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - reference;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - reference;
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

TriangleMesh convexHull(const std::vector<Eigen::Vector3d>& points) {
  TriangleMesh result;
  if (points.size() < 4) return result;
  std::vector<Point> cgal_points;
  cgal_points.reserve(points.size());
  for (const auto& p : points) cgal_points.emplace_back(p.x(), p.y(), p.z());

  // convex_hull_3 writes a degenerate (flat or empty) mesh for inputs without volume; find four
  // affinely independent points first with exact predicates so that never happens.
  const Point& p0 = cgal_points[0];
  size_t i1 = 1;
  while (i1 < cgal_points.size() && cgal_points[i1] == p0) ++i1;
  if (i1 == cgal_points.size()) return result;
  size_t i2 = i1 + 1;
  while (i2 < cgal_points.size() && CGAL::collinear(p0, cgal_points[i1], cgal_points[i2])) ++i2;
  if (i2 >= cgal_points.size()) return result;
  size_t i3 = i2 + 1;
  while (i3 < cgal_points.size() && CGAL::coplanar(p0, cgal_points[i1], cgal_points[i2], cgal_points[i3])) ++i3;
  if (i3 >= cgal_points.size()) return result;

  Hull hull;
  CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), hull);
  std::unordered_map<Hull::Vertex_index, int> index_of;
  for (auto v : hull.vertices()) {
    index_of[v] = static_cast<int>(result.vertices.size());
    const Point& p = hull.point(v);
    result.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : hull.faces()) {
    Eigen::Vector3i tri;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
      if (k < 3) tri[k] = index_of.at(v);
      ++k;
    }
    if (k == 3) result.triangles.push_back(tri);
  }
  return result;
}

}  // namespace sg::geometry
