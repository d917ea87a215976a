#include "sphereguard/geometry/triangle_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <unordered_map>

namespace sg::geometry {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Hull = CGAL::Surface_mesh<Point>;
// convex_hull_3 returns its vertices and faces in an order that depends on where its
// triangulation's faces happened to be allocated: the same points give the same hull in
// another order after an unrelated change of the heap's history (another thread count,
// another build). The samples drawn on the hull follow that order, so the fit would change
// with it. Sorted, the order depends on the geometry alone: vertices by coordinates, each
// triangle rotated to start at its smallest index (orientation kept), triangles sorted.
void canonicalizeOrder(TriangleMesh& mesh) {
  std::vector<int> order(mesh.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](int i) { return std::array<double, 3>{mesh.vertices[i].x(), mesh.vertices[i].y(), mesh.vertices[i].z()}; };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<int> new_index(order.size());
  std::vector<Eigen::Vector3d> vertices(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    new_index[static_cast<size_t>(order[i])] = static_cast<int>(i);
    vertices[i] = mesh.vertices[static_cast<size_t>(order[i])];
  }
  for (auto& t : mesh.triangles) {
    Eigen::Vector3i r(new_index[t[0]], new_index[t[1]], new_index[t[2]]);
    while (r[0] > r[1] || r[0] > r[2]) r = Eigen::Vector3i(r[1], r[2], r[0]);
    t = r;
  }
  std::sort(mesh.triangles.begin(), mesh.triangles.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return std::array<int, 3>{a[0], a[1], a[2]} < std::array<int, 3>{b[0], b[1], b[2]};
  });
  mesh.vertices = std::move(vertices);
}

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
  canonicalizeOrder(result);
  return result;
}

}  // namespace sg::geometry
