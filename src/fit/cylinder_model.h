#pragma once
// The paper's cylinder model (DESIGN.md §2.1): the link as a cylinder around its principal
// axis, covered by n evenly spaced spheres of the covering radius sqrt(r_c² + (l/2)²).
#include <vector>

#include <Eigen/Core>

#include "sphereguard/fit/sphere_set.h"
#include "sphereguard/geometry/mesh_shape.h"

namespace sg::fit {

// The cylinder that encloses a link's geometry around its principal axis.
struct LinkCylinder {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();  // start of the axis segment (t = 0)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();       // unit direction
  double radius = 0;   // r_c: largest radial distance of the geometry from the axis
  double length = 0;   // L: extent of the geometry along the axis
};

LinkCylinder measureLinkCylinder(const geometry::MeshShape& shape);

// Covering radius of one of n spheres spread over the cylinder.
double cylinderModelRadius(const LinkCylinder& cylinder, int n);

// n >= 1 spheres, centers at l/2, 3l/2, ... along the axis, all of the covering radius.
std::vector<Sphere> cylinderModel(const LinkCylinder& cylinder, int n);
std::vector<Sphere> cylinderModel(const geometry::MeshShape& shape, int n);

}  // namespace sg::fit
