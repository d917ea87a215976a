#pragma once
// A plain triangle mesh (no CGAL): what the robot layer hands to fitting and simulation.
#include <Eigen/Geometry>  // Isometry3d, AlignedBox3d
#include <vector>

namespace sg::robot {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices, counter-clockwise seen from outside

  bool empty() const { return triangles.empty(); }
  // Appends `other` transformed by `transform`.
  void append(const Mesh& other, const Eigen::Isometry3d& transform);
  // Axis-aligned bounds of the vertices; min > max when empty.
  Eigen::AlignedBox3d bounds() const;
};

}  // namespace sg::robot
