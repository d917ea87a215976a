#include "sphereguard/fit/cylinder_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sg::fit {

LinkCylinder measureLinkCylinder(const geometry::MeshShape& shape) {
  const auto [centroid, axis_raw] = shape.principalAxis();
  const Eigen::Vector3d axis = axis_raw.normalized();
  // The surface's vertices bound everything that must be covered; their convex hull is the
  // solid when the surface is open, so the extents are the same either way.
  double t_min = std::numeric_limits<double>::infinity();
  double t_max = -t_min;
  double radial_max = 0;
  for (const auto& v : shape.surface().vertices) {
    const Eigen::Vector3d d = v - centroid;
    const double t = d.dot(axis);
    t_min = std::min(t_min, t);
    t_max = std::max(t_max, t);
    radial_max = std::max(radial_max, (d - t * axis).norm());
  }
  LinkCylinder cylinder;
  cylinder.axis = axis;
  cylinder.axis_point = centroid + t_min * axis;
  cylinder.length = std::max(0.0, t_max - t_min);
  cylinder.radius = radial_max;
  return cylinder;
}

double cylinderModelRadius(const LinkCylinder& cylinder, int n) {
  const double spacing = cylinder.length / std::max(1, n);
  return std::sqrt(cylinder.radius * cylinder.radius + 0.25 * spacing * spacing);
}

std::vector<Sphere> cylinderModel(const LinkCylinder& cylinder, int n) {
  n = std::max(1, n);
  const double spacing = cylinder.length / n;
  const double radius = cylinderModelRadius(cylinder, n);
  std::vector<Sphere> spheres(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    spheres[static_cast<size_t>(i)].center = cylinder.axis_point + (0.5 + i) * spacing * cylinder.axis;
    spheres[static_cast<size_t>(i)].radius = radius;
  }
  return spheres;
}

std::vector<Sphere> cylinderModel(const geometry::MeshShape& shape, int n) {
  return cylinderModel(measureLinkCylinder(shape), n);
}

}  // namespace sg::fit
