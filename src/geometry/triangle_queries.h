#pragma once
// Fast double-precision triangle queries (Eigen only): closest point on a triangle, triangle/
// box overlap, and a bounding volume hierarchy for nearest-point queries on a triangle soup.
// CGAL's AABB tree answers the same questions through its generic kernel interface several
// times slower; the fitter asks them ~1e5-1e6 times per link.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sphereguard/geometry/triangle_mesh.h"

namespace sg::geometry {

// Closest point to p on triangle (a, b, c); degenerate triangles are handled as segments.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c);

// Whether the closed triangle and the closed box share a point (separating axis test).
bool triangleIntersectsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                           const Eigen::AlignedBox3d& box);

// Immutable after construction; queries are const and thread-safe.
class TriangleBvh {
 public:
  TriangleBvh() = default;
  explicit TriangleBvh(const TriangleMesh& mesh);

  struct Nearest {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    double squared_distance = 0;
    int triangle = -1;  // index into the mesh's triangles
  };
  // Nearest point of the surface; triangle == -1 for an empty hierarchy.
  Nearest nearest(const Eigen::Vector3d& p) const;
  bool empty() const { return corners_.empty(); }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int first = 0;  // leaf: first triangle in order_; inner: index of the left child
    int count = 0;  // leaf: triangle count; inner: 0 (right child is left + 1)
  };
  int buildNode(int begin, int end, std::vector<Eigen::Vector3d>& centroids);

  std::vector<Node> nodes_;
  std::vector<int> order_;                  // triangle indices, leaves hold contiguous runs
  std::vector<Eigen::Matrix3d> corners_;    // per position in order_: columns a, b, c
};

}  // namespace sg::geometry
