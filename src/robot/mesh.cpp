#include "sphereguard/robot/mesh.h"

#include <Eigen/Geometry>

namespace sg::robot {

void Mesh::append(const Mesh& other, const Eigen::Isometry3d& transform) {
  const int offset = static_cast<int>(vertices.size());
  vertices.reserve(vertices.size() + other.vertices.size());
  for (const auto& v : other.vertices) vertices.push_back(transform * v);
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

Eigen::AlignedBox3d Mesh::bounds() const {
  Eigen::AlignedBox3d box;  // default-constructed box is empty (min > max)
  for (const auto& v : vertices) box.extend(v);
  return box;
}

}  // namespace sg::robot
