#include "sphereguard/fit/mirror.h"

#include <algorithm>
#include <limits>

namespace sg::fit {
namespace {

Eigen::Vector3d vertexCentroid(const geometry::MeshShape& shape) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const auto& vertices = shape.surface().vertices;
  for (const auto& v : vertices) sum += v;
  return vertices.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(vertices.size()));
}

// Largest distance from a's vertices, mirrored into b's frame, to b's surface. At most
// ~2000 vertices per link: the residual is a check, not a certificate.
double oneWayResidual(const geometry::MeshShape& a, const Eigen::Isometry3d& a_pose, const geometry::MeshShape& b,
                      const Eigen::Isometry3d& b_pose, const MirrorPlane& plane) {
  const auto& vertices = a.surface().vertices;
  const size_t stride = std::max<size_t>(1, vertices.size() / 2000);
  const Eigen::Isometry3d b_inverse = b_pose.inverse();
  double worst = 0;
  for (size_t i = 0; i < vertices.size(); i += stride)
    worst = std::max(worst, b.distanceToSurface(b_inverse * plane.reflect(a_pose * vertices[i])));
  return worst;
}

}  // namespace

MirrorPlane detectMirrorPlane(const std::vector<MirrorPair>& pairs) {
  MirrorPlane plane;
  if (pairs.empty()) return plane;
  std::vector<Eigen::Vector3d> from_c, to_c;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  for (const auto& p : pairs) {
    from_c.push_back(p.from_pose * vertexCentroid(*p.from));
    to_c.push_back(p.to_pose * vertexCentroid(*p.to));
    direction += from_c.back() - to_c.back();
  }
  if (direction.norm() < 1e-12) {
    plane.residual = std::numeric_limits<double>::infinity();
    return plane;
  }
  plane.normal = direction.normalized();
  double offset = 0;
  for (size_t i = 0; i < pairs.size(); ++i) offset += plane.normal.dot(0.5 * (from_c[i] + to_c[i]));
  plane.offset = offset / static_cast<double>(pairs.size());
  for (const auto& p : pairs) {
    plane.residual = std::max(plane.residual, oneWayResidual(*p.from, p.from_pose, *p.to, p.to_pose, plane));
    plane.residual = std::max(plane.residual, oneWayResidual(*p.to, p.to_pose, *p.from, p.from_pose, plane));
  }
  return plane;
}

std::vector<Sphere> mirrorSpheres(const std::vector<Sphere>& spheres, const MirrorPair& pair, const MirrorPlane& plane) {
  const Eigen::Isometry3d to_inverse = pair.to_pose.inverse();
  std::vector<Sphere> mirrored;
  for (const auto& s : spheres) {
    Sphere m = s;
    m.center = to_inverse * plane.reflect(pair.from_pose * s.center);
    mirrored.push_back(m);
  }
  return mirrored;
}

}  // namespace sg::fit
